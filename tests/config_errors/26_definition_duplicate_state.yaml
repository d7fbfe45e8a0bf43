# expect: @behaviors/duplicate_state.yaml:8:11: error: states[1].name: duplicate state name 'pause' (first defined on line 5)
schema_version: 1
behavior:
  plugin: state_machine
  params: { definition: behaviors/duplicate_state.yaml }
