# expect: 5:25: error: behavior.params.definition: no such file 'tests/config_errors/behaviors/no_such_behaviour.yaml'
schema_version: 1
behavior:
  plugin: state_machine
  params: { definition: behaviors/no_such_behaviour.yaml }
