# expect: 6:15: error: behavior.params.head_rad: expected a list of 3 numbers, got 2
schema_version: 1
behavior:
  plugin: hold_posture
  params:
    head_rad: [0.0, -0.3]
