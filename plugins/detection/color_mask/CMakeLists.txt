pawprint_add_plugin(NAME color_mask STAGE detection
  SOURCES color_mask.cpp color_mask_core.cpp
  LIBRARIES pawprint_vision)
# The row loops are written for the vectoriser, which GCC runs from -O3 on.
set_source_files_properties(color_mask_core.cpp PROPERTIES COMPILE_OPTIONS "-O3")
