# tests of core/fuzzy
slidingarm_add_test(test_fuzzy_sets SOURCES test_fuzzy_sets.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_type_reducer SOURCES test_type_reducer.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_fuzzy_model SOURCES test_fuzzy_model.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_fuzzy_no_alloc SOURCES test_fuzzy_no_alloc.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_fuzzy_evaluate SOURCES test_fuzzy_evaluate.cpp LIBS slidingarm::core LABELS core)

# Figures for the README (not a test: it prints, it asserts nothing):
#   build/<dir>/tests/core/fuzzy/bench_fuzzy_model
add_executable(bench_fuzzy_model bench_fuzzy_model.cpp)
slidingarm_target_settings(bench_fuzzy_model)
target_link_libraries(bench_fuzzy_model PRIVATE slidingarm::core)
