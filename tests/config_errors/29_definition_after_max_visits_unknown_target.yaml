# expect: @behaviors/after_max_visits_unknown_target.yaml:8:29: error: states[0].after_max_visits.to: no state named 'serach' (did you mean 'search'?); states: locate, search
schema_version: 1
behavior:
  plugin: state_machine
  params: { definition: behaviors/after_max_visits_unknown_target.yaml }
