# The main job: the reach_mark behaviour on the simulator. `pawprint run configs/reach_mark.yaml`
# (or `bash scripts/demo.sh`). Stages: color_mask detection, calibration mapping, exact leg IK
# for both front legs. The other configs differ only in the `detection:` / `mapping:` lines
# (docs/reach_mark.md, "Switching stages").
schema_version: 1
robot:
  description: robots/ers7.yaml
scheduler:
  period_ms: 32
backend:
  plugin: mujoco_sim
  params:
    world: worlds/reach_mark.yaml
    third_person_px: [320, 240]   # the contact sheet's third-person view
mark: { shape: square, size_m: 0.04 }   # the mark the behaviour looks for (docs/detection.md, "The floor check")
pipeline:
  detection: { plugin: color_mask }
  mapping: { plugin: calibration }
  reach:
    left_front: { plugin: ers7_leg_ik, params: { leg: LF } }
    right_front: { plugin: ers7_leg_ik, params: { leg: RF } }
behavior:
  plugin: state_machine
  params:
    definition: ../behaviors/reach_mark.yaml
