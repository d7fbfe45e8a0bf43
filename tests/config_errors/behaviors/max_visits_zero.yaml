# A state that may never be entered: max_visits below 1 (tests/config_errors/28_*).
schema_version: 1
initial: search
states:
  - name: search
    skill: wait
    max_visits: 0
    after_max_visits: { finish: not_found }
    transitions: [{ on: succeeded, to: search }]
