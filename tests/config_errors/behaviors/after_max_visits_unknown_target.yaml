# after_max_visits names no state (tests/config_errors/29_*).
schema_version: 1
initial: locate
states:
  - name: locate
    skill: wait
    max_visits: 3
    after_max_visits: { to: serach }
    transitions: [{ on: succeeded, to: locate }]
  - name: search
    skill: wait
    transitions: [{ on: succeeded, finish: not_found }]
