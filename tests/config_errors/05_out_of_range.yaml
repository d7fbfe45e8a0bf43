# expect: 6:22: error: behavior.params.max_speed_rad_s: expected a number in [0.01, 10], got -3
schema_version: 1
behavior:
  plugin: hold_posture
  params:
    max_speed_rad_s: -3
