# The folders are layers (README, Architecture): no include points up or sideways.
add_test(NAME architecture_layers
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckLayers.cmake)
set_tests_properties(architecture_layers PROPERTIES LABELS architecture)

# Every C++ file is in the project's clang-format style (.clang-format).
find_program(SLIDINGARM_CLANG_FORMAT clang-format)
if(SLIDINGARM_CLANG_FORMAT)
  add_test(NAME architecture_format
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DCLANG_FORMAT=${SLIDINGARM_CLANG_FORMAT}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckFormat.cmake)
  set_tests_properties(architecture_format PROPERTIES LABELS architecture)
else()
  message(STATUS "clang-format not found: architecture_format skipped (scripts/deps.sh --test installs it)")
endif()
