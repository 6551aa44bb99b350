# tests of core/tune
slidingarm_add_test(test_tune_spec SOURCES test_tune_spec.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_tuner SOURCES test_tuner.cpp LIBS slidingarm::core LABELS core)
