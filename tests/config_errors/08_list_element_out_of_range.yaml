# expect: 6:26: error: behavior.params.front_leg_rad[1]: expected each element in [-2.3, 2.3], got 5
schema_version: 1
behavior:
  plugin: hold_posture
  params:
    front_leg_rad: [0.0, 5, 0.5]
