pawprint_add_plugin(NAME ers7_leg_ik STAGE reach SOURCES ers7_leg_ik.cpp)
