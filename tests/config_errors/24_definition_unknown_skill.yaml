# expect: @behaviors/unknown_skill.yaml:6:12: error: states[0].skill: no skill plugin named 'wiat' (did you mean 'wait'?); registered: ...wait...
schema_version: 1
behavior:
  plugin: state_machine
  params: { definition: behaviors/unknown_skill.yaml }
