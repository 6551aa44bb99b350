# Reliability: bad input, faults (divergence, failing writes, signals) and load.
# test_bad_input and test_cli_faults run the built executable through QProcess.
foreach(t test_bad_input test_cli_faults)
  slidingarm_add_test(${t} SOURCES ${t}.cpp LIBS slidingarm_io LABELS reliability app TIMEOUT 600)
  add_dependencies(${t} slidingarm)
  target_compile_definitions(${t} PRIVATE SLIDINGARM_EXE="$<TARGET_FILE:slidingarm>")
endforeach()

# Failing writes in-process: scenario files, the run CSV, chart images.
slidingarm_add_test(test_write_faults SOURCES test_write_faults.cpp
  LIBS slidingarm_ui slidingarm_io LABELS reliability)

# The worker and the window under load and faults (threads: run these under TSan too).
slidingarm_add_test(test_worker_load SOURCES test_worker_load.cpp
  LIBS slidingarm_ui slidingarm_io LABELS reliability ui slow TIMEOUT 900)
slidingarm_add_test(test_window_faults SOURCES test_window_faults.cpp
  LIBS slidingarm_ui slidingarm_io LABELS reliability ui)
add_dependencies(test_window_faults slidingarm)
target_compile_definitions(test_window_faults PRIVATE SLIDINGARM_EXE="$<TARGET_FILE:slidingarm>")
