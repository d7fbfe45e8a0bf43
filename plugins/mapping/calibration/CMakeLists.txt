pawprint_add_plugin(NAME calibration STAGE mapping SOURCES calibration_mapper.cpp intrinsics_fit.cpp)
