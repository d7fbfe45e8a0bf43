# Checker floor and a mark that moves along a closed path (for mark tracking).
schema_version: 1
name: checker_moving_mark
floor: {kind: checker, colour: [150, 150, 150], colour2: [90, 90, 90], tile_m: 0.1}
lighting: {preset: bright, intensity: 0.8, ambient: 0.3}
marks:
  - name: target
    shape: disc
    size_m: 0.05
    colour: [220, 20, 20]
    position_m: [0.25, -0.1]
    path: {waypoints_m: [[0.25, 0.1], [0.35, 0.1], [0.35, -0.1]], speed_m_s: 0.05, loop: true}
