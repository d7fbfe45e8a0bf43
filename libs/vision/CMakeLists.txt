# pawprint_vision: the image helpers that need OpenCV (colour model, the mark colour test, raw frame
# files, PNG/JPEG I/O, Image <-> cv::Mat views, detection overlays). Core only, so that the core
# does not depend on OpenCV.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
file(GLOB vision_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pawprint_add_library(vision LAYER lib SOURCES ${vision_sources}
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  PUBLIC_LIBRARIES pawprint_core ${OpenCV_LIBS})
target_include_directories(pawprint_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# The per-pixel kernels are written for the vectoriser, which GCC runs from -O3 on.
set_source_files_properties(src/mark_color.cpp src/color.cpp PROPERTIES COMPILE_OPTIONS "-O3")
