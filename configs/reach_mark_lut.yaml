# The reach_mark behaviour with lookup-table mapping (color_mask detection): only the `mapping:` lines
# differ from configs/reach_mark.yaml. `pawprint run configs/reach_mark_lut.yaml`. The tables were built in the reach
# stance (posture reach_stance) at twenty head poses, ten per front paw (mirrored in pan), chosen
# greedily to cover as much of the usable zone as fixed views can (scripts/choose_table_poses.py:
# each pose the one adding most to `pawprint reach-zone --head ...`; 40.9 of the 42.2 cm2 per paw
# that any head pose gives), by
#   pawprint build-lut --world configs/worlds/reach_mark.yaml --posture reach_stance \
#     --head=-1.30,0.80,-0.26 --out configs/tables/ers7_reach_stance_head_-1.30_0.80_-0.26.lut
# (and likewise for the other poses). A table is used only at its head pose, body height and
# attitude, so `pawprint reach-zone --config configs/reach_mark_lut.yaml` computes this config's zone from these
# poses alone; locate_mark locates from them (the mapper's fixed_head_poses, docs/reach_mark.md).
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
  mapping:
    plugin: lookup_table
    params:
      tables:
        - tables/ers7_reach_stance_head_-1.30_0.80_-0.26.lut
        - tables/ers7_reach_stance_head_-1.30_-0.80_-0.26.lut
        - tables/ers7_reach_stance_head_-1.00_0.70_-0.26.lut
        - tables/ers7_reach_stance_head_-1.00_-0.70_-0.26.lut
        - tables/ers7_reach_stance_head_-0.90_0.50_-0.26.lut
        - tables/ers7_reach_stance_head_-0.90_-0.50_-0.26.lut
        - tables/ers7_reach_stance_head_-1.15_0.80_-0.26.lut
        - tables/ers7_reach_stance_head_-1.15_-0.80_-0.26.lut
        - tables/ers7_reach_stance_head_-0.85_0.40_-0.26.lut
        - tables/ers7_reach_stance_head_-0.85_-0.40_-0.26.lut
        - tables/ers7_reach_stance_head_-0.95_0.50_-0.26.lut
        - tables/ers7_reach_stance_head_-0.95_-0.50_-0.26.lut
        - tables/ers7_reach_stance_head_-1.00_0.50_-0.26.lut
        - tables/ers7_reach_stance_head_-1.00_-0.50_-0.26.lut
        - tables/ers7_reach_stance_head_-0.90_0.40_-0.26.lut
        - tables/ers7_reach_stance_head_-0.90_-0.40_-0.26.lut
        - tables/ers7_reach_stance_head_-1.05_0.70_-0.26.lut
        - tables/ers7_reach_stance_head_-1.05_-0.70_-0.26.lut
        - tables/ers7_reach_stance_head_-0.80_0.60_-0.26.lut
        - tables/ers7_reach_stance_head_-0.80_-0.60_-0.26.lut
      head_tolerance_rad: 0.02
  reach:
    left_front: { plugin: ers7_leg_ik, params: { leg: LF } }
    right_front: { plugin: ers7_leg_ik, params: { leg: RF } }
behavior:
  plugin: state_machine
  params:
    definition: ../behaviors/reach_mark.yaml
