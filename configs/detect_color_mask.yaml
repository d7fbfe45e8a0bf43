# Mark detection with the colour mask (the origin report's "virtual mask", docs/background.md §8), for
#   pawprint detect --config configs/detect_color_mask.yaml IMAGE... [--overlay OUT.png] [--mask OUT.png]
# The defaults suit a red mark from dim to bright light; every key is listed by
# `pawprint schema color_mask`. Tune the thresholds by looking at --mask.
schema_version: 1
pipeline:
  detection:
    plugin: color_mask
    params:
      window_px: 9          # k: the side of the sliding window
      min_window_fill: 0.4  # a mark fills at least 40% of the best window
      min_area_px: 20
      color_space: auto     # RGB thresholds on RGB frames, YCbCr thresholds on ERS-7 frames
