# Sony AIBO ERS-7 robot description: the one source of every ERS-7 number in Pawprint.
# Read by pawprint::load_robot_model (libs/kinematics/src/robot_loader.cpp); see
# docs/kinematics.md. Facts and their derivations: docs/background.md.
#
# Frame (docs/background.md §1): the body frame, origin at the centre of the four J1 anchors, x forward,
# y left, z up. Every point and axis is given at the zero pose (all joints 0: legs straight down,
# head looking forward). Units are in the key names (_mm, _deg, _rad, _kg, _rad_s, _px); the
# loader converts to metres and radians.
#
# Source tags (repositories and versions in docs/background.md §11):
#   KIN    Tekkotsu project/ms/config/ERS-7.kin (kinematic tree)
#   INFO   Tekkotsu Shared/ERS7Info.h (outputRanges, MaxOutputSpeed, camera, ball of foot)
#   WB     Webots projects/robots/sony/aibo/protos/AiboErs7.proto (R2022a, FLU axes)
#   TKCFG  Tekkotsu project/ms/config/tekkotsu.xml, Model:ERS-7:calibration (same commit as KIN)
#   POS    Tekkotsu project/ms/data/motion/aibo/stand.pos
#   derived: computed from tagged numbers, the comment says how.
#
# A joint entry:
#   offset_mm        the joint's axis point relative to the previous joint's axis point of the same
#                    chain (for the first joint of a chain: relative to the body origin)
#   axis             unit direction; a positive angle turns by the right-hand rule about it
#   limits_deg       [min, max]; defaults are INFO outputRanges (other sources in the comments)
#   max_speed_rad_s  INFO MaxOutputSpeed ("rad/ms" in the header, but only rad/s makes sense)
#   masses           point masses of the link this joint moves; com_mm relative to this joint's
#                    axis point, body axes at the zero pose (WB centerOfMass turned into body axes
#                    by its solid frames; a WB Physics without centerOfMass sits at the solid origin)

schema_version: 1
name: ERS-7
ball_radius_mm: 11.7165   # INFO BallOfFootRadius = 23.433/2 (KIN comment: diameter 26; WB collision sphere r = 17)

legs:
  LF:
    j1:
      offset_mm: [65, 0, 0]          # KIN rotor r = 65; WB LEFT_FORELEG_J1 anchor (0.065, 0, 0)
      axis: [0, -1, 0]               # KIN α = 90°; WB axis (0, -1, 0); + swings the paw forward
      limits_deg: [-115, 130]        # INFO (KIN -130..115, WB -120..135)
      max_speed_rad_s: 4.86510529    # INFO
      masses:
        - {name: lf_j1_link, mass_kg: 0.05, com_mm: [0, 0, 0]}         # WB PHXFORELEG_J1
    j2:
      offset_mm: [0, 62.5, 0]        # KIN elvtr d = -62.5; WB J2 anchor (0, 0.0625, 0)
      axis: [1, 0, 0]                # WB LEFT_FORELEG_J2 axis; + lifts the paw outward
      limits_deg: [-10, 88]          # INFO (KIN same; WB -30..93 for LF only)
      max_speed_rad_s: 5.27962099    # INFO
      masses:
        - {name: lf_thigh, mass_kg: 0.073, com_mm: [0, 0, -40]}        # WB PHXFORELEG_J2 (0, 0, -0.04)
    j3:
      offset_mm: [9, 4.7, -69.5]     # KIN knee d = 9, r = 69.5, foot d = -4.7; WB J3 anchor (0.009, 0.0047, -0.0695)
      axis: [0, -1, 0]               # WB LEFT_FORELEG_J3 axis; + bends the knee (paw forward and up)
      limits_deg: [-25, 122]         # INFO (WB -30..127)
      max_speed_rad_s: 5.27962099    # INFO
      masses:
        - {name: lf_shank, mass_kg: 0.073, com_mm: [0, 0, -40]}        # WB PHXFORELEG_J3 (0, -0.04, 0) in the J3 solid frame (derived: body axes)
    ball:                            # ball-of-foot centre, from the knee axis point
      length_mm: 65.434              # KIN LFrFootFrame r
      angle_deg: -4.4088             # KIN LFrFootFrame θ: turned about the j3 axis from straight down (-z)
  RF:
    j1:
      offset_mm: [65, 0, 0]          # KIN; WB RIGHT_FORELEG_J1 anchor (0.065, 0, 0)
      axis: [0, -1, 0]               # WB; + swings the paw forward
      limits_deg: [-115, 130]        # INFO
      max_speed_rad_s: 4.86510529    # INFO
      masses:
        - {name: rf_j1_link, mass_kg: 0.05, com_mm: [0, 0, 0]}         # WB PHXFORELEG_J1
    j2:
      offset_mm: [0, -62.5, 0]       # KIN d = 62.5; WB J2 anchor (0, -0.0625, 0)
      axis: [-1, 0, 0]               # WB RIGHT_FORELEG_J2 axis; + lifts the paw outward
      limits_deg: [-10, 88]          # INFO (WB -15..93)
      max_speed_rad_s: 5.27962099    # INFO
      masses:
        - {name: rf_thigh, mass_kg: 0.073, com_mm: [0, 0, -40]}        # WB PHXFORELEG_J2
    j3:
      offset_mm: [9, -4.7, -69.5]    # KIN knee d = -9, foot d = 4.7; WB J3 anchor (0.009, -0.0047, -0.0695)
      axis: [0, -1, 0]               # WB RIGHT_FORELEG_J3 axis
      limits_deg: [-25, 122]         # INFO
      max_speed_rad_s: 5.27962099    # INFO
      masses:
        - {name: rf_shank, mass_kg: 0.073, com_mm: [0, 0, -40]}        # WB PHXFORELEG_J3 (derived: body axes)
    ball:
      length_mm: 65.434              # KIN RFrFootFrame r
      angle_deg: -4.4088             # KIN RFrFootFrame θ
  LH:
    j1:
      offset_mm: [-65, 0, 0]         # KIN r = -65; WB LEFT_HINDLEG_J1 anchor (-0.065, 0, 0)
      axis: [0, 1, 0]                # KIN α = -90°; WB axis (0, 1, 0); + swings the paw backward
      limits_deg: [-130, 115]        # INFO (KIN same, WB -135..120)
      max_speed_rad_s: 4.86510529    # INFO
      masses:
        - {name: lh_j1_link, mass_kg: 0.05, com_mm: [0, 0, 0]}         # WB PHXHINDLEG_J1
    j2:
      offset_mm: [0, 62.5, 0]        # KIN d = 62.5; WB J2 anchor (0, 0.0625, 0)
      axis: [1, 0, 0]                # WB LEFT_HINDLEG_J2 axis
      limits_deg: [-10, 88]          # INFO (WB -15..93)
      max_speed_rad_s: 5.27962099    # INFO
      masses:
        - {name: lh_thigh, mass_kg: 0.073, com_mm: [0, 0, -40]}        # WB PHXHINDLEG_J2 (0, 0, -0.04)
    j3:
      offset_mm: [-9, 4.7, -69.5]    # KIN knee d = -9, foot d = 4.7; WB J3 anchor (-0.009, 0.0047, -0.0695)
      axis: [0, 1, 0]                # WB LEFT_HINDLEG_J3 axis; + bends the knee (paw backward and up)
      limits_deg: [-25, 122]         # INFO (WB -30..127)
      max_speed_rad_s: 5.27962099    # INFO
      masses:
        - {name: lh_shank, mass_kg: 0.073, com_mm: [0, 0, -40]}        # WB PHXHINDLEG_J3 (0, -0.04, 0) in the J3 solid frame (derived: body axes)
    ball:
      length_mm: 67.647              # KIN LBkFootFrame r
      angle_deg: -11.537             # KIN LBkFootFrame θ
  RH:
    j1:
      offset_mm: [-65, 0, 0]         # KIN; WB RIGHT_HINDLEG_J1 anchor (-0.065, 0, 0)
      axis: [0, 1, 0]                # WB
      limits_deg: [-130, 115]        # INFO
      max_speed_rad_s: 4.86510529    # INFO
      masses:
        - {name: rh_j1_link, mass_kg: 0.05, com_mm: [0, 0, 0]}         # WB PHXHINDLEG_J1
    j2:
      offset_mm: [0, -62.5, 0]       # KIN d = -62.5; WB J2 anchor (0, -0.0625, 0)
      axis: [-1, 0, 0]               # WB RIGHT_HINDLEG_J2 axis
      limits_deg: [-10, 88]          # INFO
      max_speed_rad_s: 5.27962099    # INFO
      masses:
        - {name: rh_thigh, mass_kg: 0.073, com_mm: [0, 0, -40]}        # WB PHXHINDLEG_J2
    j3:
      offset_mm: [-9, -4.7, -69.5]   # KIN knee d = 9, foot d = -4.7; WB J3 anchor (-0.009, -0.0047, -0.0695)
      axis: [0, 1, 0]                # WB RIGHT_HINDLEG_J3 axis
      limits_deg: [-25, 122]         # INFO
      max_speed_rad_s: 5.27962099    # INFO
      masses:
        - {name: rh_shank, mass_kg: 0.073, com_mm: [0, 0, -40]}        # WB PHXHINDLEG_J3 (derived: body axes)
    ball:
      length_mm: 67.647              # KIN RBkFootFrame r
      angle_deg: -11.537             # KIN RBkFootFrame θ

head:
  tilt:
    offset_mm: [67.5, 0, 19.5]       # KIN NECK:tilt d = 19.5, r = 67.5; WB NECK_TILT anchor (0.0675, 0, 0.0195)
    axis: [0, -1, 0]                 # KIN α = 90°; WB axis (0, -1, 0); + looks up
    limits_deg: [-75, 0]             # INFO (KIN same; WB -80..3)
    max_speed_rad_s: 3.18522588      # INFO
    masses:
      - {name: neck, mass_kg: 0.015, com_mm: [0, 0, 0]}                # WB neck tilt Physics (at the solid origin, on the axis)
  pan:
    offset_mm: [0, 0, 0]             # KIN: the pan origin is the tilt point (WB 80 mm higher on the same axis line)
    axis: [0, 0, 1]                  # KIN α = -90°; WB HEAD_PAN axis (0, 1, 0) in the neck frame = +z (derived); + looks left
    limits_deg: [-88, 88]            # INFO (KIN -90..90, WB -93..93)
    max_speed_rad_s: 10.0574598      # INFO
    masses:
      - {name: head_base, mass_kg: 0.01, com_mm: [0, 0, 80]}          # WB PHXHEADBASE at its solid origin (0, 0.08, 0) in the neck frame (derived)
  nod:
    offset_mm: [0, 0, 80]            # KIN NECK:nod d = 80; WB HEAD_PAN anchor (0, 0.08, 0) in the neck frame (derived)
    axis: [0, -1, 0]                 # WB HEAD_TILT axis (1, 0, 0) in the pan frame = -y (derived); + looks up
    limits_deg: [-15, 45]            # INFO (KIN same; WB -20..50)
    max_speed_rad_s: 5.78140315      # INFO
    masses:
      - {name: head, mass_kg: 0.19, com_mm: [40, 0, 0]}                # WB PHXHEAD (0, 0, -0.04) in the head frame (derived: body axes)
      - {name: left_ear, mass_kg: 0.005, com_mm: [-11, 42, 14.5]}      # WB PHXEAR at LEFT_EAR anchor (-0.042, 0.0145, 0.011) head frame (derived)
      - {name: right_ear, mass_kg: 0.005, com_mm: [-11, -42, 14.5]}    # WB PHXEAR at RIGHT_EAR anchor (0.042, 0.0145, 0.011) head frame (derived)
  camera:
    offset_mm: [81.06, 0, -14.6]     # from the nod axis point: KIN camera branch r = 14.6, d = 81.06; WB HEAD_CAM (0, -0.0146, -0.08106)
    right: [0, -1, 0]                # image-right direction at the zero pose (KIN CameraFrame x)
    down: [0, 0, -1]                 # image-down (KIN CameraFrame y)
    optical_axis: [1, 0, 0]          # KIN CameraFrame z; WB camera looks along its local +x (FLU)

camera:
  width_px: 208                      # INFO CameraResolutionX; WB camera_width
  height_px: 160                     # INFO CameraResolutionY; WB camera_height
  horizontal_fov_deg: 56.9           # INFO CameraHorizFOV; WB fieldOfView 0.993092 rad = 56.90°
  vertical_fov_deg: 45.2             # INFO CameraVertFOV (WB's square pixels imply 45.25)
  intrinsics: fov                    # which set intrinsics() returns: fov (from the two FOVs) or calibrated
  calibrated:                        # TKCFG (Bouguet's Camera Calibration Toolbox, images of 208x160)
    fx_px: 198.807                   # focal_len_x (K11)
    fy_px: 200.333                   # focal_len_y (K22)
    cx_px: 102.689                   # principle_point_x (K13); the source does not state its pixel-origin convention
    cy_px: 85.0399                   # principle_point_y (K23)
    distortion: [-0.147005, 0.38485, -0.00347777, 0.00012873, 0]   # kc1_r2, kc2_r4, kc3_tan1, kc4_tan2, kc5_r6 (k1, k2, p1, p2, k3)

body:
  masses:
    - {name: trunk, mass_kg: 0.613, com_mm: [0, 0, -20]}               # WB PHXBODY centerOfMass (0, 0, -0.02)
    - {name: tail_tilt_link, mass_kg: 0.001, com_mm: [-102, 0, 33]}    # WB tail tilt Physics at TAIL_TILT anchor (-0.102, 0, 0.033), on the axis
    - {name: tail_pan_link, mass_kg: 0.005, com_mm: [-102, 0, 33]}     # WB PHXTAIL at the same point (on both tail axes)

other_joints:                        # joints outside the kinematic chains: limits and speeds only
  tail_tilt: {limits_deg: [5, 60], max_speed_rad_s: 15.1625479}      # INFO (KIN/WB 0..65)
  tail_pan: {limits_deg: [-45, 45], max_speed_rad_s: 15.1625479}     # INFO (KIN/WB -60..60)
  mouth: {limits_deg: [-55, -3], max_speed_rad_s: 10.1447263}        # INFO (KIN -55..0, WB -60..0)

shapes:                              # the robot's own link shapes (libs/kinematics body_shapes.hpp): the simulator's
  # geoms (sim/src/mjcf.cpp) and the self-occlusion mask both come from here. Zero pose, body
  # coordinates, mm; link: the joint whose link carries the shape (trunk: fixed to the body).
  # derived: these numbers reproduce the geometry the MJCF builder made from hard-coded rules
  # before they moved here (ball radius r = 11.7165): trunk box spanning 1.5× the J1 anchors'
  # |x| (65), 0.8× and 0.55× the J2 anchors' |y| (62.5); J1 spheres 1.2 r (visual only); thigh
  # capsule J2 point → J3 point, radius r; shank capsule J3 point → ball centre, 0.8 r; paw
  # sphere r at the ball centre (contact); neck capsule tilt/pan point → nod point, r; head box
  # centred halfway from the nod point to the lens, half sizes 0.45/0.35/0.35 × that distance
  # (82.3644 mm), ending just behind the lens. rgba: how the simulator draws it (default the
  # shell 0.82 0.82 0.85 1; joints 0.25 0.25 0.28 1). collides: a contact geom in the simulator.
  - {name: trunk, link: trunk, kind: box, centre_mm: [0, 0, 0], half_size_mm: [97.5, 50, 34.375], collides: true}
  - {name: lf_shoulder, link: lf_j1, kind: sphere, centre_mm: [65, 0, 0], radius_mm: 14.0598, rgba: [0.25, 0.25, 0.28, 1]}
  - {name: lf_thigh, link: lf_j2, kind: capsule, from_mm: [65, 62.5, 0], to_mm: [74, 67.2, -69.5], radius_mm: 11.7165}
  - {name: lf_shank, link: lf_j3, kind: capsule, from_mm: [74, 67.2, -69.5], to_mm: [68.9699468515292, 67.2, -134.7403779980125], radius_mm: 9.3732}
  - {name: lf_paw, link: lf_j3, kind: sphere, centre_mm: [68.9699468515292, 67.2, -134.7403779980125], radius_mm: 11.7165, collides: true, rgba: [0.25, 0.25, 0.28, 1]}
  - {name: rf_shoulder, link: rf_j1, kind: sphere, centre_mm: [65, 0, 0], radius_mm: 14.0598, rgba: [0.25, 0.25, 0.28, 1]}
  - {name: rf_thigh, link: rf_j2, kind: capsule, from_mm: [65, -62.5, 0], to_mm: [74, -67.2, -69.5], radius_mm: 11.7165}
  - {name: rf_shank, link: rf_j3, kind: capsule, from_mm: [74, -67.2, -69.5], to_mm: [68.9699468515292, -67.2, -134.7403779980125], radius_mm: 9.3732}
  - {name: rf_paw, link: rf_j3, kind: sphere, centre_mm: [68.9699468515292, -67.2, -134.7403779980125], radius_mm: 11.7165, collides: true, rgba: [0.25, 0.25, 0.28, 1]}
  - {name: lh_hip, link: lh_j1, kind: sphere, centre_mm: [-65, 0, 0], radius_mm: 14.0598, rgba: [0.25, 0.25, 0.28, 1]}
  - {name: lh_thigh, link: lh_j2, kind: capsule, from_mm: [-65, 62.5, 0], to_mm: [-74, 67.2, -69.5], radius_mm: 11.7165}
  - {name: lh_shank, link: lh_j3, kind: capsule, from_mm: [-74, 67.2, -69.5], to_mm: [-60.47055260881026, 67.2, -135.7802433783177], radius_mm: 9.3732}
  - {name: lh_paw, link: lh_j3, kind: sphere, centre_mm: [-60.47055260881026, 67.2, -135.7802433783177], radius_mm: 11.7165, collides: true, rgba: [0.25, 0.25, 0.28, 1]}
  - {name: rh_hip, link: rh_j1, kind: sphere, centre_mm: [-65, 0, 0], radius_mm: 14.0598, rgba: [0.25, 0.25, 0.28, 1]}
  - {name: rh_thigh, link: rh_j2, kind: capsule, from_mm: [-65, -62.5, 0], to_mm: [-74, -67.2, -69.5], radius_mm: 11.7165}
  - {name: rh_shank, link: rh_j3, kind: capsule, from_mm: [-74, -67.2, -69.5], to_mm: [-60.47055260881026, -67.2, -135.7802433783177], radius_mm: 9.3732}
  - {name: rh_paw, link: rh_j3, kind: sphere, centre_mm: [-60.47055260881026, -67.2, -135.7802433783177], radius_mm: 11.7165, collides: true, rgba: [0.25, 0.25, 0.28, 1]}
  - {name: neck, link: head_pan, kind: capsule, from_mm: [67.5, 0, 19.5], to_mm: [67.5, 0, 99.5], radius_mm: 11.7165, rgba: [0.25, 0.25, 0.28, 1]}
  - {name: head, link: head_nod, kind: box, centre_mm: [108.03, 0, 92.2], half_size_mm: [37.06395053148006, 28.82751708004004, 28.82751708004004], collides: true}

postures:                            # named joint sets; joints not given are 0
  webots_default:                    # WB proto default: J3 = 30° (p0), neck tilt -30°, nod +30°, body pitched 0.05 rad nose-down
    joints_deg: {lf_j3: 30, rf_j3: 30, lh_j3: 30, rh_j3: 30, head_tilt: -30, head_nod: 30}
  tekkotsu_stand:                    # POS (generic aibo/ folder: maybe not ERS-7-specific)
    joints_rad: {lf_j1: 0.028518, lf_j2: -0.046542, lf_j3: 0.325868,
                 rf_j1: -0.011116, rf_j2: -0.017453, rf_j3: 0.408716,
                 lh_j1: -0.080376, lh_j2: -0.011635, lh_j3: 0.678121,
                 rh_j1: -0.057036, rh_j2: -0.040724, rh_j3: 0.627227}
  reach_crouch:                      # the reach stance of behaviors/reach_mark.yaml: front paws 12 cm ahead of and 11 cm below the body origin, hind paws 6.5 cm behind it (docs/reach_mark.md)
    joints_rad: {lf_j1: -0.19, lf_j3: 1.39, rf_j1: -0.19, rf_j3: 1.39,
                 lh_j1: -0.89, lh_j3: 1.88, rh_j1: -0.89, rh_j3: 1.88}
  reach_stance:                      # the widest reach zone the stance search found that the robot can also get into without dragging a foot (docs/reach_mark.md, "The reach zone"): body 112.5 mm high, 0.25 rad nose down, front paws 35 mm ahead of their J1 anchor (J2 0), hind paws 15 mm behind the body origin; 42.2 cm2 usable per front paw (2.5 mm cells, 40 mm mark, reach checked at the head poses locate decides from with a 2.5 mm reach margin: weight shift 3.8 mm), planted transition from webots_default in 2 steps per hind foot. Found by:
    # pawprint reach-zone --config configs/reach_mark.yaml --search --heights-mm 105,110,112.5,115,117.5,120 --pitches-rad 0.2,0.225,0.25,0.275,0.3,0.325 --front-x-mm 15,20,25,30,35 --front-out-mm 0 --hind-x-mm 15,20,25,30
    # (720 candidates; the two best, 43.1 cm2, need 3 steps per hind foot; this one, 5th, needs 2 and the smallest weight shift of the top five. 71 of the best were dropped: no planted transition)
    joints_rad: {lf_j1: -0.278267, lf_j3: 1.863140, rf_j1: -0.278267, rf_j3: 1.863140,
                 lh_j1: -1.170420, lh_j3: 1.149622, rh_j1: -1.170420, rh_j3: 1.149622}
default_posture: webots_default
