# tests of core/control
slidingarm_add_test(test_control_params SOURCES test_control_params.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_switching SOURCES test_switching.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_control_laws SOURCES test_control_laws.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_finite_time SOURCES test_finite_time.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_closed_loop SOURCES test_closed_loop.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_controller_registry SOURCES test_controller_registry.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_sta SOURCES test_sta.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_fsmc SOURCES test_fsmc.cpp LIBS slidingarm::core LABELS core)
