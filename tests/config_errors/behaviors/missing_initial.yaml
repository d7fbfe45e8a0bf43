# A behaviour definition without `initial` (tests/config_errors/22_*).
schema_version: 1
states:
  - name: stand
    skill: wait
    transitions: [{ on: succeeded, finish: succeeded }]
