# expect: 3:25: error: scheduler.period_ms: expected a number in [1, 1000], got 0
schema_version: 1
scheduler: { period_ms: 0 }
behavior: { plugin: hold_posture }
