# libFuzzer targets (-DSLIDINGARM_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++); see docs/reliability.md.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SLIDINGARM_FUZZ needs clang's libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# Coverage feedback from the code under test, not only from the harness.
foreach(target slidingarm_cli slidingarm_io slidingarm_core)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

add_executable(fuzz_scenario fuzz_scenario.cpp)
slidingarm_target_settings(fuzz_scenario)
target_compile_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_scenario PRIVATE slidingarm_io)

# A fixed number of runs from a fixed seed, starting from the shipped presets;
# new inputs go to a corpus in the build tree, the presets are never written.
set(FUZZ_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/corpus/scenario)
file(MAKE_DIRECTORY ${FUZZ_CORPUS})
add_test(NAME fuzz_scenario
  COMMAND fuzz_scenario -runs=20000 -seed=1 -max_len=8192 -timeout=10
          -dict=${CMAKE_CURRENT_SOURCE_DIR}/scenario.dict
          ${FUZZ_CORPUS} ${PROJECT_SOURCE_DIR}/resources/scenarios)
set_tests_properties(fuzz_scenario PROPERTIES LABELS "fuzz" TIMEOUT 900)

# The command line: argument vectors through `run`'s parser (nothing is run).
add_executable(fuzz_cli fuzz_cli.cpp)
slidingarm_target_settings(fuzz_cli)
target_compile_options(fuzz_cli PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_cli PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_cli PRIVATE slidingarm_cli)
set(FUZZ_CLI_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/corpus/cli)
file(MAKE_DIRECTORY ${FUZZ_CLI_CORPUS})
add_test(NAME fuzz_cli
  COMMAND fuzz_cli -runs=20000 -seed=1 -max_len=512 -timeout=10 -close_fd_mask=3
          -dict=${CMAKE_CURRENT_SOURCE_DIR}/cli.dict ${FUZZ_CLI_CORPUS})
set_tests_properties(fuzz_cli PROPERTIES LABELS "fuzz" TIMEOUT 900
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
