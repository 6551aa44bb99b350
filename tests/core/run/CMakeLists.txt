# tests of core/run
slidingarm_add_test(test_pacer SOURCES test_pacer.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_spec SOURCES test_spec.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_stop_token SOURCES test_stop_token.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_run_limits SOURCES test_run_limits.cpp LIBS slidingarm::core LABELS core)
