# A state's skill parameters break the skill's schema (tests/config_errors/25_*).
schema_version: 1
initial: pause
states:
  - name: pause
    skill: wait
    params: { durration_s: 1, duration_s: -2 }
    transitions: [{ on: succeeded, finish: succeeded }]
