# expect: @behaviors/max_visits_zero.yaml:7:17: error: states[0].max_visits: expected an integer >= 1 (how often the state may be entered), got 0
schema_version: 1
behavior:
  plugin: state_machine
  params: { definition: behaviors/max_visits_zero.yaml }
