# Mark detection by shape: Canny edges, Hough circles for discs, quadrilaterals for squares,
# gated by the mark colour, for
#   pawprint detect --config configs/detect_hough_shape.yaml IMAGE... [--overlay OUT.png] [--mask OUT.png]
# --mask shows the Canny edges. Every key is listed by `pawprint schema hough_shape`.
schema_version: 1
pipeline:
  detection:
    plugin: hough_shape
    params:
      channel: redness      # edges of the Cr band: only reddish things have edges
      canny_high: 60
      min_area_px: 40
      color_gate: true      # keep shapes that are mostly mark-coloured
