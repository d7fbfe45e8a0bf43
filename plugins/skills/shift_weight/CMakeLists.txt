pawprint_add_plugin(NAME shift_weight STAGE skill SOURCES shift_weight.cpp)
