# expect: 4:3: error: pipeline.detector: unknown stage (did you mean 'detection'?); known: detection, mapping, reach
schema_version: 1
pipeline:
  detector:
    plugin: color_mask
behavior: { plugin: hold_posture }
