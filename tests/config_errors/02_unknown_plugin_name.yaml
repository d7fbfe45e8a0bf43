# expect: 4:11: error: behavior.plugin: no behavior plugin named 'hold_postur' (did you mean 'hold_posture'?); registered: ...
schema_version: 1
behavior:
  plugin: hold_postur
