# expect: @behaviors/bad_skill_param.yaml:7:15: error: states[0].params.durration_s: unknown parameter for skill plugin 'wait' (did you mean 'duration_s'?); known: duration_s
# expect: @behaviors/bad_skill_param.yaml:7:43: error: states[0].params.duration_s: expected a number in [0, 1000000], got -2
schema_version: 1
behavior:
  plugin: state_machine
  params: { definition: behaviors/bad_skill_param.yaml }
