# expect: 2:17: error: schema_version: unsupported schema_version 2; this pawprint reads 1
schema_version: 2
behavior: { plugin: hold_posture }
