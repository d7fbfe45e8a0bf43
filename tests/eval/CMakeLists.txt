pawprint_add_test(test_eval SOURCES eval_test.cpp)
