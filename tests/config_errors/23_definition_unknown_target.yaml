# expect: @behaviors/unknown_target.yaml:3:10: error: initial: no state named 'strat' (did you mean 'start'?); states: start, search
# expect: @behaviors/unknown_target.yaml:8:30: error: states[0].transitions[0].to: no state named 'serach' (did you mean 'search'?); states: start, search
schema_version: 1
behavior:
  plugin: state_machine
  params: { definition: behaviors/unknown_target.yaml }
