# Folders are layers: a file includes from its own folder or from a folder below it,
# never from one above or beside it, and core/ includes no Qt. ui/ is rooms, each a layer
# (plot and worker on its ground, the window on top); no file lies in ui/ itself; and the
# headless commands (app/cli, app/bench) include of ui/ the plot room alone: they link
# the plot library, not the window (main.cpp takes the window's entry, ui/window, too).
# No two units (a source with its header) of ui/ or app/ include each other.
#   cmake -DSOURCE_DIR=<repo> -P CheckLayers.cmake
# Each folder's rank, from the ground up; folders of one rank may not include each other.
foreach(entry "core/params=0" "core/math=0" "core/dynamics=1" "core/fuzzy=2" "core/control=3"
              "core/sim=4" "core/run=5" "core/tune=6" "core/study=7" "io=7"
              "ui/plot=8" "ui/worker=8" "ui/settings=9" "ui/runs=9" "ui/views=9"
              "ui/export=10" "ui/tools=10" "ui/window=11"
              "app/bench=12" "app/cli=13" "app=14")
  string(REPLACE "=" ";" pair "${entry}")
  list(GET pair 0 folder)
  list(GET pair 1 r)
  set(RANK_${folder} ${r})
endforeach()

function(folder_of path out)  # the layer folder of a repository-relative path
  foreach(f core/params core/math core/dynamics core/fuzzy core/control core/sim core/run
            core/tune core/study app/bench app/cli io ui/plot ui/worker ui/settings ui/runs ui/views
            ui/export ui/tools ui/window ui app)
    string(LENGTH "${f}/" n)
    string(SUBSTRING "${path}" 0 ${n} head)
    if(head STREQUAL "${f}/")
      set(${out} ${f} PARENT_SCOPE)
      return()
    endif()
  endforeach()
  set(${out} "" PARENT_SCOPE)
endfunction()

set(failures "")
set(edges "")
file(GLOB_RECURSE sources RELATIVE "${SOURCE_DIR}"
  "${SOURCE_DIR}/core/*.h" "${SOURCE_DIR}/core/*.cpp" "${SOURCE_DIR}/io/*.h"
  "${SOURCE_DIR}/io/*.cpp" "${SOURCE_DIR}/ui/*.h" "${SOURCE_DIR}/ui/*.cpp"
  "${SOURCE_DIR}/app/*.h" "${SOURCE_DIR}/app/*.cpp")
set(checked 0)
foreach(src IN LISTS sources)
  folder_of("${src}" from)
  if(from STREQUAL "")
    continue()
  endif()
  if(from STREQUAL "ui")
    list(APPEND failures "${src}: lies in ui/ itself, in no room")
    continue()
  endif()
  get_filename_component(dir "${src}" DIRECTORY)
  file(STRINGS "${SOURCE_DIR}/${src}" lines REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS lines)
    math(EXPR checked "${checked} + 1")
    if(line MATCHES "#[ \t]*include[ \t]*<(Q[A-Za-z]*)" AND from MATCHES "^core/")
      list(APPEND failures "${src}: includes Qt (<${CMAKE_MATCH_1}>); core/ has no Qt")
      continue()
    endif()
    if(NOT line MATCHES "#[ \t]*include[ \t]*\"([^\"]+)\"")
      continue()
    endif()
    set(inc "${CMAKE_MATCH_1}")
    # Resolve as the compiler does here: beside the file, then the include roots.
    set(target "")
    foreach(candidate "${dir}/${inc}" "core/${inc}" "app/${inc}" "ui/${inc}" "${inc}")
      if(EXISTS "${SOURCE_DIR}/${candidate}")
        set(target "${candidate}")
        break()
      endif()
    endforeach()
    if(target STREQUAL "")
      continue()  # generated (moc) or not in the tree
    endif()
    # A unit is a source with its header (a.cpp and a.h): two units of ui/ or app/ never
    # include each other.
    string(REGEX REPLACE "\\.(h|cpp)$" "" unit_from "${src}")
    string(REGEX REPLACE "\\.(h|cpp)$" "" unit_to "${target}")
    if(NOT unit_from STREQUAL unit_to AND src MATCHES "^(ui|app)/")
      list(APPEND edges "${unit_from}>${unit_to}")
    endif()
    folder_of("${target}" to)
    if(to STREQUAL "" OR to STREQUAL from)
      continue()
    endif()
    if(from MATCHES "^app/(cli|bench)$" AND to MATCHES "^ui/" AND NOT to STREQUAL "ui/plot")
      list(APPEND failures "${src}: includes \"${inc}\" (${to}): the commands take only ui/plot")
      continue()
    endif()
    if(from STREQUAL "app" AND to MATCHES "^ui/" AND NOT to MATCHES "^ui/(plot|window)$")
      list(APPEND failures "${src}: includes \"${inc}\" (${to}): main opens the window alone")
      continue()
    endif()
    if(NOT RANK_${to} LESS RANK_${from})
      list(APPEND failures "${src}: includes \"${inc}\" (${to}), which is not below ${from}")
    endif()
  endforeach()
endforeach()

list(REMOVE_DUPLICATES edges)
foreach(edge IN LISTS edges)
  string(REPLACE ">" ";" pair "${edge}")
  list(GET pair 0 a)
  list(GET pair 1 b)
  list(FIND edges "${b}>${a}" back)
  if(a STRLESS b AND back GREATER -1)
    list(APPEND failures "${a} and ${b} include each other (a loop: give one a narrow interface)")
  endif()
endforeach()

if(failures)
  list(JOIN failures "\n  " text)
  message(FATAL_ERROR "upward or sideways includes:\n  ${text}")
endif()
message(STATUS "layers: ${checked} includes checked, none points up or sideways, no loop")
