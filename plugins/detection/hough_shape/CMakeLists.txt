pawprint_add_plugin(NAME hough_shape STAGE detection
  SOURCES hough_shape.cpp hough_shape_core.cpp
  LIBRARIES pawprint_vision)
