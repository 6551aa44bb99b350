# The installed binary works from the prefix alone: it prints the project
# version, lists the installed presets, and runs one headless, both by preset
# name (embedded resource) and by the installed file's path.
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/ExpectedFiles.cmake)

set(bin ${PREFIX}/bin/slidingarm)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

# Run from an unrelated directory so nothing is found by accident in the
# source or build tree.
function(run_installed out_var)
  execute_process(COMMAND ${bin} ${ARGN} WORKING_DIRECTORY ${WORK}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    list(JOIN ARGN " " args)
    message(FATAL_ERROR "`slidingarm ${args}` exited with ${rc}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

# --version: the CMake project version, as a whole word.
run_installed(out --version)
string(REPLACE "." "\\." version_re "${VERSION}")
if(NOT out MATCHES "(^|[^0-9.])${version_re}([^0-9.]|$)")
  message(FATAL_ERROR "`slidingarm --version` printed \"${out}\", which lacks the project version ${VERSION}")
endif()

# presets: every installed scenario file is listed by name.
file(GLOB installed_presets ${PREFIX}/share/slidingarm/scenarios/*.json)
set(names "")
foreach(file IN LISTS installed_presets)
  get_filename_component(name ${file} NAME_WE)
  list(APPEND names ${name})
endforeach()
if(NOT "paper-sine" IN_LIST names)
  message(FATAL_ERROR "paper-sine.json is not installed in ${PREFIX}/share/slidingarm/scenarios (found: ${names})")
endif()
run_installed(out presets)
foreach(name IN LISTS names)
  if(NOT out MATCHES "(^|[^a-z0-9-])${name}([^a-z0-9-]|$)")
    message(FATAL_ERROR "`slidingarm presets` does not list ${name}:\n${out}")
  endif()
endforeach()

# run: a short headless run writes the promised CSV and JSON.
set(duration 0.5)
set(last_step_from 0.49) # the last control step lands within 10 ms of the end
set(columns t q1 q2 dq1 dq2 qd1 qd2 e1 e2 tau1 tau2 s1 s2)
set(number_re "^-?[0-9]+(\\.[0-9]*)?([eE][-+]?[0-9]+)?$")

function(check_run dir)
  set(csv ${dir}/trajectory.csv)
  if(NOT EXISTS ${csv} OR NOT EXISTS ${dir}/metrics.json)
    message(FATAL_ERROR "run did not write ${csv} and ${dir}/metrics.json")
  endif()
  file(STRINGS ${csv} lines)
  list(POP_FRONT lines header)
  string(REPLACE "," ";" header "${header}")
  foreach(column IN LISTS columns)
    if(NOT column IN_LIST header)
      message(FATAL_ERROR "${csv}: no column ${column} in the header ${header}")
    endif()
  endforeach()
  list(LENGTH header width)
  list(FIND header t t_col)
  list(LENGTH lines rows)
  # At 1 kHz, 0.5 s is 500 steps; a run that stops early or skips steps has fewer.
  if(rows LESS 50)
    message(FATAL_ERROR "${csv}: ${rows} rows for ${duration} s")
  endif()
  # Every row is complete and finite, and t starts at 0 and increases.
  set(previous "")
  foreach(line IN LISTS lines)
    string(REPLACE "," ";" row "${line}")
    list(LENGTH row n)
    if(NOT n EQUAL width)
      message(FATAL_ERROR "${csv}: row \"${line}\" has ${n} fields, the header ${width}")
    endif()
    foreach(value IN LISTS row)
      if(NOT value MATCHES "${number_re}")
        message(FATAL_ERROR "${csv}: \"${value}\" in row \"${line}\" is not a finite number")
      endif()
    endforeach()
    list(GET row ${t_col} t)
    if(previous STREQUAL "")
      if(NOT t EQUAL 0)
        message(FATAL_ERROR "${csv}: first row at t = ${t}, expected 0")
      endif()
    elseif(NOT previous LESS t)
      message(FATAL_ERROR "${csv}: t goes from ${previous} to ${t}")
    endif()
    set(previous ${t})
  endforeach()
  if(t GREATER duration OR t LESS last_step_from)
    message(FATAL_ERROR "${csv}: last row at t = ${t}, expected within 10 ms before ${duration}")
  endif()
  file(READ ${dir}/metrics.json json)
  string(JSON type ERROR_VARIABLE json_error TYPE "${json}")
  if(json_error OR NOT type STREQUAL "OBJECT")
    message(FATAL_ERROR "${dir}/metrics.json is not a JSON object: ${json_error}")
  endif()
endfunction()

run_installed(out run :paper-sine --duration ${duration} --out ${WORK}/by-name)
check_run(${WORK}/by-name)
run_installed(out run ${PREFIX}/share/slidingarm/scenarios/paper-sine.json
  --duration ${duration} --out ${WORK}/by-path)
check_run(${WORK}/by-path)
# The embedded preset and the installed file are the same scenario, and runs
# are deterministic: the two trajectories agree byte for byte.
file(SHA256 ${WORK}/by-name/trajectory.csv by_name)
file(SHA256 ${WORK}/by-path/trajectory.csv by_path)
if(NOT by_name STREQUAL by_path)
  message(FATAL_ERROR "`run :paper-sine` and `run <installed paper-sine.json>` wrote different trajectories")
endif()

# Only system libraries are linked, so the installed binary carries no
# RUNPATH (Debian policy; a $ORIGIN path would also make it relocatable by accident).
find_program(READELF readelf)
if(READELF)
  slidingarm_run(dynamic ${READELF} -d ${bin})
  if(dynamic MATCHES "\\((RPATH|RUNPATH)\\)[^\n]*")
    message(FATAL_ERROR "${bin} has ${CMAKE_MATCH_0}")
  endif()
endif()

# The installed Python module imports from the prefix alone and runs the same trajectory
# as the installed program.
if(PYTHON)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PREFIX}/lib/python3/dist-packages
      ${PYTHON} -c "import slidingarm, hashlib, csv, sys
r = slidingarm.run(':paper-sine', loop={'duration': float(sys.argv[3])})
rows = list(csv.DictReader(open(sys.argv[1])))
assert slidingarm.__file__.startswith(sys.argv[2]), slidingarm.__file__
assert r.trajectory['q1'].tolist() == [float(x['q1']) for x in rows]
print('ok')" ${WORK}/by-name/trajectory.csv ${PREFIX} ${duration}
    WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "ok")
    message(FATAL_ERROR "the installed module failed (${rc}):\n${out}\n${err}")
  endif()
endif()
