# expect: 4:16: error: robot.description: no such file 'tests/config_errors/robots/ers9.yaml'
schema_version: 1
robot:
  description: robots/ers9.yaml
behavior: { plugin: hold_posture }
