# expect: 10:12: error: mark.shape: 'triangle' is not one of square, disc, any
# expect: 11:12: error: mark.size_m: expected a number in [0.005, 1], got 0
# expect: 12:19: error: mark.size_tolerance: size_tolerance must lie strictly between 0 and 1, got 1
# expect: 13:19: error: mark.max_elongation: expected a number in [1, 10], got 0.5
# expect: 14:12: error: mark.color: 'purple' is not one of red, orange, yellow, green, cyan, blue, magenta, any
# expect: 15:22: error: mark.hue_tolerance_deg: hue_tolerance_deg must be above 0, got 0
# expect: 16:19: error: mark.min_saturation: expected a number in [0, 0.95], got 1
schema_version: 1
mark:
  shape:   triangle
  size_m:  0
  size_tolerance: 1
  max_elongation: 0.5
  color:   purple
  hue_tolerance_deg: 0
  min_saturation: 1
