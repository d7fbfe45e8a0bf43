# expect: 4:3: error: behavior: missing required key 'plugin'
schema_version: 1
behavior:
  params: { hold_s: 2 }
