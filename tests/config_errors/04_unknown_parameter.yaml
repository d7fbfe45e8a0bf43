# expect: 6:5: error: behavior.params.max_sped_rad_s: unknown parameter for behavior plugin 'hold_posture' (did you mean 'max_speed_rad_s'?); known: head_rad, front_leg_rad, hind_leg_rad, max_speed_rad_s, hold_s
schema_version: 1
behavior:
  plugin: hold_posture
  params:
    max_sped_rad_s: 2.0
