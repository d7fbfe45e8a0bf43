# A state names a skill that is not registered (tests/config_errors/24_*).
schema_version: 1
initial: pause
states:
  - name: pause
    skill: wiat
    transitions: [{ on: succeeded, finish: succeeded }]
