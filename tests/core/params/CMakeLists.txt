slidingarm_add_test(test_params SOURCES test_params.cpp LIBS slidingarm::core LABELS core)
