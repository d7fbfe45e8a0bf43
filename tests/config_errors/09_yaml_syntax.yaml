# expect: 6:1: error: YAML syntax: end of map flow not found
schema_version: 1
behavior:
  plugin: hold_posture
  params: { hold_s: 2
