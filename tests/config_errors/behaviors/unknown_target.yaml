# The initial state and a transition target name no state (tests/config_errors/23_*).
schema_version: 1
initial: strat
states:
  - name: start
    skill: wait
    transitions:
      - { on: succeeded, to: serach }
  - name: search
    skill: wait
    transitions: [{ on: succeeded, finish: succeeded }]
