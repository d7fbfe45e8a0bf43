pawprint_add_plugin(NAME hold_posture STAGE behavior SOURCES hold_posture.cpp)
