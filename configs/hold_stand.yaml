# Stand still in the Webots default posture (knees 30°, head tilt -30°, nod +30°).
# Needs a backend to run; `pawprint check configs/hold_stand.yaml` validates it.
schema_version: 1
scheduler:
  period_ms: 32
behavior:
  plugin: hold_posture
  params:
    head_rad: [-0.5236, 0.0, 0.5236]
    front_leg_rad: [0.0, 0.0, 0.5236]
    hind_leg_rad: [0.0, 0.0, 0.5236]
    max_speed_rad_s: 1.0
