# tests of core/sim
slidingarm_add_test(test_reference SOURCES test_reference.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_metrics SOURCES test_metrics.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_scenario SOURCES test_scenario.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_simulation SOURCES test_simulation.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_plant_agreement SOURCES test_plant_agreement.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_no_allocation SOURCES test_no_allocation.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_range_ends SOURCES test_range_ends.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_snapshot SOURCES test_snapshot.cpp LIBS slidingarm::core LABELS core)
