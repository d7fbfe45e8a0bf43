# The reach demo: plain grey floor, bright light, a red 4 cm square in the left front paw's reach
# zone from reach_stance, the stance of behaviors/reach_mark.yaml (that paw stands near
# (0.099, 0.067) m; the mark lies near the middle of its usable zone, `pawprint reach-zone`).
schema_version: 1
name: reach_mark
floor: {kind: plain, colour: [128, 128, 128]}
lighting: {preset: bright, direction: [0.3, 0.2, -1]}
robot: {position_m: [0, 0], yaw_deg: 0}
marks:
  - {name: target, shape: square, size_m: 0.04, colour: [220, 20, 20], position_m: [0.135, 0.105], yaw_deg: 15}
