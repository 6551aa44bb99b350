# tests of core/math
slidingarm_add_test(test_random SOURCES test_random.cpp LIBS slidingarm::core LABELS core)
