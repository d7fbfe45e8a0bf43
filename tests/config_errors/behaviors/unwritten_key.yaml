# shift_weight needs the paw locate_mark chooses (blackboard reach.leg), but runs first (tests/config_errors/31_*).
schema_version: 1
initial: shift
states:
  - name: shift
    skill: shift_weight
    transitions: [{ on: succeeded, to: locate }]
  - name: locate
    skill: locate_mark
    transitions: [{ on: succeeded, finish: succeeded }]
