# pawprint_vision: the image helpers that need OpenCV (colour model, the mark colour test, raw frame
# files, PNG/JPEG I/O, Image <-> cv::Mat views, detection overlays). Kept apart from the framework
# core so that the core does not depend on OpenCV.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

add_library(pawprint_vision SHARED
  src/color.cpp
  src/cv_view.cpp
  src/frame_file.cpp
  src/image_io.cpp
  src/mark_color.cpp
  src/overlay.cpp)
target_include_directories(pawprint_vision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pawprint_vision PUBLIC pawprint_framework ${OpenCV_LIBS})
target_include_directories(pawprint_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# The per-pixel kernels are written for the vectoriser, which GCC runs from -O3 on.
set_source_files_properties(src/mark_color.cpp src/color.cpp PROPERTIES COMPILE_OPTIONS "-O3")
