# The reach_mark behaviour with lookup-table mapping (color_mask detection): only the `mapping:` lines
# differ from configs/reach_mark.yaml. `pawprint run configs/reach_mark_lut.yaml`. The tables were built
# in the reach stance (posture reach_crouch) at the behaviour's two locate poses
# (behaviors/reach_mark.yaml, locate_poses_rad) by
#   pawprint build-lut --world configs/worlds/reach_mark.yaml --posture reach_crouch \
#     --head=-1.30,0.33,-0.2 --out configs/tables/ers7_reach_crouch_head_-1.30_0.33_-0.2.lut
# (and --head=-1.30,-0.33,-0.2 for the other). After the weight shift the body is lower than the
# tables were built at, so the `relocate` state finds no table and the first location is used.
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
pipeline:
  detection: { plugin: color_mask }
  mapping:
    plugin: lookup_table
    params:
      tables: [tables/ers7_reach_crouch_head_-1.30_0.33_-0.2.lut, tables/ers7_reach_crouch_head_-1.30_-0.33_-0.2.lut]
      head_tolerance_rad: 0.02
  reach:
    left_front: { plugin: ers7_leg_ik, params: { leg: LF } }
    right_front: { plugin: ers7_leg_ik, params: { leg: RF } }
behavior:
  plugin: state_machine
  params:
    definition: ../behaviors/reach_mark.yaml
