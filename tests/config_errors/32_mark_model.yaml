# expect: 7:12: error: mark.shape: 'triangle' is not one of square, disc, any
# expect: 8:12: error: mark.size_m: expected a number in [0.005, 1], got 0
# expect: 9:19: error: mark.size_tolerance: size_tolerance must lie strictly between 0 and 1, got 1
# expect: 10:19: error: mark.max_elongation: expected a number in [1, 10], got 0.5
schema_version: 1
mark:
  shape:   triangle
  size_m:  0
  size_tolerance: 1
  max_elongation: 0.5
