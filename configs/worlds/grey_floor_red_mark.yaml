# Plain grey floor, bright light, one red square mark in front of the robot.
schema_version: 1
name: grey_floor_red_mark
floor: {kind: plain, colour: [128, 128, 128]}
lighting: {preset: bright, direction: [0.3, 0.2, -1]}
robot: {position_m: [0, 0], yaw_deg: 0}
marks:
  - {name: target, shape: square, size_m: 0.04, colour: [220, 20, 20], position_m: [0.25, 0.02], yaw_deg: 15}
