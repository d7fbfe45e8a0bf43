# The reach_mark behaviour with lookup-table mapping (color_mask detection): only the `mapping:` lines
# differ from configs/reach_mark.yaml. `pawprint run configs/reach_mark_lut.yaml`. The tables were built in the reach
# stance (posture reach_stance) at the behaviour's eight locate poses (behaviors/reach_mark.yaml,
# locate_poses_rad: four per front paw, chosen with `pawprint reach-zone --head` to cover as much of
# the usable zone as four fixed views can) by
#   pawprint build-lut --world configs/worlds/reach_mark.yaml --posture reach_stance \
#     --head=-1.30,0.80,-0.26 --out configs/tables/ers7_reach_stance_head_-1.30_0.80_-0.26.lut
# (and likewise for the other poses). A table is used only at its head pose, body height and
# attitude, so `pawprint reach-zone --config configs/reach_mark_lut.yaml` computes this config's zone from these
# poses alone (smaller than with calibration, which maps from any pose).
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
      tables:
        - tables/ers7_reach_stance_head_-1.30_0.80_-0.26.lut
        - tables/ers7_reach_stance_head_-1.30_-0.80_-0.26.lut
        - tables/ers7_reach_stance_head_-1.15_0.60_-0.26.lut
        - tables/ers7_reach_stance_head_-1.15_-0.60_-0.26.lut
        - tables/ers7_reach_stance_head_-1.25_1.00_-0.26.lut
        - tables/ers7_reach_stance_head_-1.25_-1.00_-0.26.lut
        - tables/ers7_reach_stance_head_-1.00_0.80_-0.26.lut
        - tables/ers7_reach_stance_head_-1.00_-0.80_-0.26.lut
      head_tolerance_rad: 0.02
  reach:
    left_front: { plugin: ers7_leg_ik, params: { leg: LF } }
    right_front: { plugin: ers7_leg_ik, params: { leg: RF } }
behavior:
  plugin: state_machine
  params:
    definition: ../behaviors/reach_mark.yaml
