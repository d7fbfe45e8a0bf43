# expect: @behaviors/max_visits_unpaired.yaml:7:17: error: states[0].max_visits: max_visits needs `after_max_visits: { to: STATE }` or `{ finish: WORD }` in the same state (where the machine goes instead of entering it once more)
# expect: @behaviors/max_visits_unpaired.yaml:11:23: error: states[1].after_max_visits: after_max_visits needs `max_visits: N` in the same state (how often the state may be entered before after_max_visits applies)
schema_version: 1
behavior:
  plugin: state_machine
  params: { definition: behaviors/max_visits_unpaired.yaml }
