# Tests of app/: the scenario reader and writer, and the command line as a user runs it.
slidingarm_add_test(test_scenario_io SOURCES test_scenario_io.cpp LIBS slidingarm_io LABELS app)

# Runs the built executable through QProcess.
slidingarm_add_test(test_cli SOURCES test_cli.cpp LIBS slidingarm_io LABELS app TIMEOUT 600)
add_dependencies(test_cli slidingarm)
target_compile_definitions(test_cli PRIVATE
  SLIDINGARM_EXE="$<TARGET_FILE:slidingarm>"
  SLIDINGARM_SCHEMA_FILE="${PROJECT_SOURCE_DIR}/resources/scenario.schema.json"
  SLIDINGARM_VERSION="${PROJECT_VERSION}")

# `slidingarm bench`, functionally (no timing is asserted).
slidingarm_add_test(test_bench_cli SOURCES test_bench_cli.cpp LIBS Qt6::Core LABELS app TIMEOUT 600)
add_dependencies(test_bench_cli slidingarm)
target_compile_definitions(test_bench_cli PRIVATE SLIDINGARM_EXE="$<TARGET_FILE:slidingarm>")

# `slidingarm sweep`: grids against single runs, Monte Carlo, specs, bad plans.
slidingarm_add_test(test_sweep SOURCES test_sweep.cpp LIBS Qt6::Core LABELS app TIMEOUT 600)
add_dependencies(test_sweep slidingarm)
target_compile_definitions(test_sweep PRIVATE SLIDINGARM_EXE="$<TARGET_FILE:slidingarm>")

# Shards, --merge and --resume: every row read is checked, damaged files refused.
slidingarm_add_test(test_sweep_files SOURCES test_sweep_files.cpp LIBS Qt6::Core LABELS app TIMEOUT 600)
add_dependencies(test_sweep_files slidingarm)
target_compile_definitions(test_sweep_files PRIVATE SLIDINGARM_EXE="$<TARGET_FILE:slidingarm>")

# The window's lockstep of runs (core/run/RunSet) against `compare` on :paper-table1.
slidingarm_add_test(test_run_set SOURCES test_run_set.cpp LIBS slidingarm_io LABELS app)
# `slidingarm tune`: the tuned file against `run`, seeds, exit codes, interruption.
slidingarm_add_test(test_tune SOURCES test_tune.cpp LIBS Qt6::Core LABELS app TIMEOUT 600)
add_dependencies(test_tune slidingarm)
target_compile_definitions(test_tune PRIVATE SLIDINGARM_EXE="$<TARGET_FILE:slidingarm>")
slidingarm_add_test(test_study SOURCES test_study.cpp LIBS Qt6::Core LABELS app TIMEOUT 600)
add_dependencies(test_study slidingarm)
target_compile_definitions(test_study PRIVATE SLIDINGARM_EXE="$<TARGET_FILE:slidingarm>")
