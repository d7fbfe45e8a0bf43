# expect: 5:1: error: pipline: unknown key (did you mean 'pipeline'?); known: schema_version, plugins, robot, backend, scheduler, pipeline, behavior, mark
schema_version: 1
behavior:
  plugin: hold_posture
pipline:
  detection: { plugin: color_mask }
