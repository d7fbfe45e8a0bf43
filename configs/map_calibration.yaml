# Pixel → floor with the camera model (the `calibration` mapper) and the colour-mask detector, for
#   pawprint map --config configs/map_calibration.yaml U V --head TILT,PAN,NOD
#   pawprint locate --config configs/map_calibration.yaml IMAGE --head TILT,PAN,NOD
#   pawprint map-accuracy --config configs/map_calibration.yaml --world WORLD --head TILT,PAN,NOD
schema_version: 1
mark: { shape: square, size_m: 0.04 }   # the floor check: locate says which detections can be the mark
robot:
  description: robots/ers7.yaml
pipeline:
  detection:
    plugin: color_mask
  mapping:
    plugin: calibration
    params:
      intrinsics: description  # fx, fy, cx, cy from the robot description's camera
      max_range_m: 1.0
