# expect: 5:11: error: behavior.params: expected a map (key: value entries), got a list
schema_version: 1
behavior:
  plugin: hold_posture
  params: [hold_s, 2]
