# Two states with one name (tests/config_errors/26_*).
schema_version: 1
initial: pause
states:
  - name: pause
    skill: wait
    transitions: [{ on: succeeded, to: pause }]
  - name: pause
    skill: wait
    transitions: [{ on: succeeded, finish: succeeded }]
