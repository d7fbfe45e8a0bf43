# Wooden planks, bright light, a red square and an orange distractor.
schema_version: 1
name: wood_floor
floor: {kind: wood, colour: [170, 120, 70], colour2: [150, 100, 55], tile_m: 0.05}
lighting: {preset: bright}
marks:
  - {name: target, shape: square, size_m: 0.04, colour: [220, 20, 20], position_m: [0.22, 0.05], yaw_deg: -20}
distractors:
  - {name: orange_ball, kind: ball, colour: [255, 130, 0], size_m: 0.05, position_m: [0.3, -0.15]}
