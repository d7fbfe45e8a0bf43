# expect: 4:13: error: scheduler.realtime: expected true or false, got 'sometimes'
schema_version: 1
scheduler:
  realtime: sometimes
behavior: { plugin: hold_posture }
