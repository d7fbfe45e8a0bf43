# expect: 12:1: error: extra: unknown key; known: schema_version, plugins, robot, backend, scheduler, pipeline, behavior, mark
# expect: 6:25: error: scheduler.period_ms: expected a number in [1, 1000], got 5000
# expect: 10:5: error: behavior.params.hold: unknown parameter for behavior plugin 'hold_posture' (did you mean 'hold_s'?); known: head_rad, front_leg_rad, hind_leg_rad, max_speed_rad_s, hold_s
# expect: 11:22: error: behavior.params.max_speed_rad_s: expected a number, got 'quick'
schema_version: 1
scheduler: { period_ms: 5000 }
behavior:
  plugin: hold_posture
  params:
    hold: 3
    max_speed_rad_s: quick
extra: true
