# `cmake --install` into an empty prefix puts exactly the expected files there.
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/ExpectedFiles.cmake)

file(REMOVE_RECURSE ${PREFIX})
slidingarm_run(log ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX})

file(GLOB_RECURSE installed LIST_DIRECTORIES false RELATIVE ${PREFIX} ${PREFIX}/*)
slidingarm_expected_files(expected ${SOURCE_DIR} ${ID})
slidingarm_compare_file_lists("install prefix ${PREFIX}" "${installed}" "${expected}")

# Installed data must be byte-identical to the sources it came from.
file(GLOB presets RELATIVE ${SOURCE_DIR}/resources/scenarios ${SOURCE_DIR}/resources/scenarios/*.json)
foreach(preset IN LISTS presets)
  file(SHA256 ${SOURCE_DIR}/resources/scenarios/${preset} want)
  file(SHA256 ${PREFIX}/share/slidingarm/scenarios/${preset} got)
  if(NOT want STREQUAL got)
    message(FATAL_ERROR "installed scenario ${preset} differs from resources/scenarios/${preset}")
  endif()
endforeach()

# The Slurm array script is installed whole and executable (sbatch runs it as a program).
set(script share/slidingarm/cluster/sweep-slurm.sh)
file(SHA256 ${SOURCE_DIR}/packaging/cluster/sweep-slurm.sh want)
file(SHA256 ${PREFIX}/${script} got)
if(NOT want STREQUAL got)
  message(FATAL_ERROR "installed ${script} differs from packaging/cluster/sweep-slurm.sh")
endif()
execute_process(COMMAND test -x ${PREFIX}/${script} RESULT_VARIABLE not_executable)
if(not_executable)
  message(FATAL_ERROR "installed ${script} is not executable")
endif()
