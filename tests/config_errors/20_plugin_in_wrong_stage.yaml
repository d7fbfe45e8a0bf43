# expect: 3:20: error: backend.plugin: no backend plugin named 'hold_posture'; registered: ...; 'hold_posture' is a behavior plugin
schema_version: 1
backend: { plugin: hold_posture }
behavior: { plugin: hold_posture }
