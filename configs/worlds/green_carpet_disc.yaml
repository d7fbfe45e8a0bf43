# Green carpet (random grain), dim light, a red disc and distractors of similar colours.
schema_version: 1
name: green_carpet_disc
floor: {kind: carpet, colour: [40, 110, 45], colour2: [25, 80, 30], tile_m: 0.004}
lighting: {preset: dim, direction: [-0.2, 0.4, -1]}
marks:
  - {name: target, shape: disc, size_m: 0.05, colour: [210, 25, 25], position_m: [0.28, -0.04]}
distractors:
  - {name: orange_ball, kind: ball, colour: [255, 130, 0], size_m: 0.05, position_m: [0.35, 0.15]}
  - {name: pink_box, kind: box, colour: [255, 120, 180], size_m: 0.04, position_m: [0.4, -0.2]}
  - {name: glare, kind: blob, colour: [255, 250, 235], size_m: 0.08, position_m: [0.22, 0.12]}
