# expect: 4:1: error: behavior: duplicate key (first given on line 3)
schema_version: 1
behavior: { plugin: hold_posture }
behavior: { plugin: hold_posture, params: { hold_s: 1 } }
