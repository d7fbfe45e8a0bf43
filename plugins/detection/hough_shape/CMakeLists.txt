pawprint_add_plugin(NAME hough_shape STAGE detection
  SOURCES hough_shape.cpp hough_shape_core.cpp
  LIBRARIES pawprint_vision)
# The search-region loops are written for the vectoriser, which GCC runs from -O3 on.
set_source_files_properties(hough_shape_core.cpp PROPERTIES COMPILE_OPTIONS "-O3")
