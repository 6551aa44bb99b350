# tests of core/run
slidingarm_add_test(test_pacer SOURCES test_pacer.cpp LIBS slidingarm::core LABELS core)
