# The reach demo: plain grey floor, bright light, a red 4 cm square within the left front paw's
# reach from the crouched stance of behaviors/reach_mark.yaml (that paw stands near (0.09, 0.07) m).
schema_version: 1
name: reach_mark
floor: {kind: plain, colour: [128, 128, 128]}
lighting: {preset: bright, direction: [0.3, 0.2, -1]}
robot: {position_m: [0, 0], yaw_deg: 0}
marks:
  - {name: target, shape: square, size_m: 0.04, colour: [220, 20, 20], position_m: [0.11, 0.045], yaw_deg: 15}
