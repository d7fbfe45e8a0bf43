# Pixel → floor with the origin report's lookup table (docs/background.md §8; the `lookup_table`
# mapper) and the
# colour-mask detector. The table was built at head (-1.0, 0, 0) rad in the default posture by
#   pawprint build-lut --world configs/worlds/grey_floor_red_mark.yaml --head=-1.0,0,0 \
#     --out configs/tables/ers7_head_-1.0_0_0.lut
# Any other head pose maps to pose_not_calibrated (docs/mapping.md).
schema_version: 1
robot:
  description: robots/ers7.yaml
pipeline:
  detection:
    plugin: color_mask
  mapping:
    plugin: lookup_table
    params:
      tables: [tables/ers7_head_-1.0_0_0.lut]
      head_tolerance_rad: 0.01
