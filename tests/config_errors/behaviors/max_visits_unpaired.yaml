# max_visits without after_max_visits and the other way round (tests/config_errors/30_*).
schema_version: 1
initial: search
states:
  - name: search
    skill: wait
    max_visits: 3
    transitions: [{ on: succeeded, to: locate }]
  - name: locate
    skill: wait
    after_max_visits: { finish: lost }
    transitions: [{ on: succeeded, to: search }]
