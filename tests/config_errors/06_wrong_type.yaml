# expect: 6:13: error: behavior.params.hold_s: expected a number, got 'forever'
schema_version: 1
behavior:
  plugin: hold_posture
  params:
    hold_s: forever
