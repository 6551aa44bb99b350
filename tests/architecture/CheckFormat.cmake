# Every C++ source of the project is in its own clang-format style (.clang-format).
#   cmake -DSOURCE_DIR=<repo> -DCLANG_FORMAT=<program> -P CheckFormat.cmake
# Fails naming each file that clang-format would change, with its first differences.
file(GLOB_RECURSE sources RELATIVE "${SOURCE_DIR}"
  "${SOURCE_DIR}/app/*.cpp" "${SOURCE_DIR}/app/*.h"
  "${SOURCE_DIR}/core/*.cpp" "${SOURCE_DIR}/core/*.h"
  "${SOURCE_DIR}/io/*.cpp" "${SOURCE_DIR}/io/*.h"
  "${SOURCE_DIR}/ui/*.cpp" "${SOURCE_DIR}/ui/*.h"
  "${SOURCE_DIR}/tests/*.cpp" "${SOURCE_DIR}/tests/*.h")
list(LENGTH sources count)
if(count EQUAL 0)
  message(FATAL_ERROR "format: no sources found under ${SOURCE_DIR}")
endif()
execute_process(
  COMMAND "${CLANG_FORMAT}" --style=file --dry-run -Werror ${sources}
  WORKING_DIRECTORY "${SOURCE_DIR}"
  RESULT_VARIABLE rc
  ERROR_VARIABLE err)
# Each violation reads "FILE:LINE:COL: error: code should be clang-formatted".
string(REGEX MATCHALL "[^\n]+:[0-9]+:[0-9]+: error: code should be clang-formatted" hits "${err}")
set(unformatted "")
foreach(hit ${hits})
  string(REGEX REPLACE ":[0-9]+:[0-9]+: error:.*" "" f "${hit}")
  list(APPEND unformatted "${f}")
endforeach()
list(REMOVE_DUPLICATES unformatted)
if(NOT rc EQUAL 0 AND NOT unformatted)
  message(FATAL_ERROR "format: clang-format failed (${rc}):\n${err}")
endif()
if(unformatted)
  list(LENGTH unformatted n)
  list(JOIN unformatted "\n  " names)
  message(FATAL_ERROR "format: ${n} of ${count} files are not in the project's style "
                      "(clang-format -i FILE mends each):\n  ${names}")
endif()
message(STATUS "format: all ${count} C++ files in the project's style")
