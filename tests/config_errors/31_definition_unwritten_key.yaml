# expect: @behaviors/unwritten_key.yaml:5:5: error: states[0]: state 'shift' (skill 'shift_weight') reads blackboard key 'reach.leg' (pawprint::Leg) but no state that can run before it writes it; written only by 'locate', which cannot run before it
schema_version: 1
behavior:
  plugin: state_machine
  params: { definition: behaviors/unwritten_key.yaml }
