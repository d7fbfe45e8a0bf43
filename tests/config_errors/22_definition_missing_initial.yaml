# expect: @behaviors/missing_initial.yaml:2:1: error: missing required key 'initial'
schema_version: 1
behavior:
  plugin: state_machine
  params: { definition: behaviors/missing_initial.yaml }
