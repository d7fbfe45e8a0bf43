# expect: 4:9: error: mark.colour: unknown parameter for the mark model (did you mean 'color'?); known: shape, size_m, size_tolerance, max_elongation, color, hue_tolerance_deg, min_saturation
# expect: 4:38: error: mark.size_tolerance: size_tolerance must lie strictly between 0 and 1, got 0
schema_version: 1
mark: { colour: red, size_tolerance: 0 }
