# expect: 5:16: error: pipeline.reach.LeftFront: reach instance names must be snake_case ([a-z][a-z0-9_]*), e.g. left_front
schema_version: 1
pipeline:
  reach:
    LeftFront: { plugin: ers7_leg_ik, params: { leg: LF } }
behavior: { plugin: hold_posture }
