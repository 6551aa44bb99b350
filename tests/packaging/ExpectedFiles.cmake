# The files an installed slidingarm consists of, relative to the prefix, in
# the places the freedesktop specifications and Debian look for them. Written
# out here rather than derived from the install rules, so that a rule that
# puts something in the wrong place fails the tests.
function(slidingarm_expected_files out source_dir id)
  set(files
    bin/slidingarm
    share/applications/${id}.desktop
    share/metainfo/${id}.metainfo.xml
    share/icons/hicolor/scalable/apps/${id}.svg
    share/doc/slidingarm/LICENSE
    share/doc/slidingarm/README.md
    share/slidingarm/cluster/sweep-slurm.sh
    share/slidingarm/cluster/study-slurm.sh
    lib/python3/dist-packages/slidingarm/__init__.py
    lib/python3/dist-packages/slidingarm/${PYTHON_MODULE})
  foreach(size 16 24 32 48 64 128 256)
    list(APPEND files share/icons/hicolor/${size}x${size}/apps/${id}.png)
  endforeach()
  file(GLOB presets RELATIVE ${source_dir}/resources/scenarios ${source_dir}/resources/scenarios/*.json)
  foreach(preset IN LISTS presets)
    list(APPEND files share/slidingarm/scenarios/${preset})
  endforeach()
  list(SORT files)
  set(${out} "${files}" PARENT_SCOPE)
endfunction()

# Fails with both lists shown unless actual and expected hold the same paths.
function(slidingarm_compare_file_lists what actual expected)
  list(SORT actual)
  list(SORT expected)
  if(NOT actual STREQUAL expected)
    set(missing ${expected})
    list(REMOVE_ITEM missing ${actual})
    set(extra ${actual})
    list(REMOVE_ITEM extra ${expected})
    list(JOIN missing "\n  " missing)
    list(JOIN extra "\n  " extra)
    message(FATAL_ERROR "${what}: file list differs\nmissing:\n  ${missing}\nunexpected:\n  ${extra}")
  endif()
endfunction()

# Runs a command, fails with its output unless it exits 0; stdout into out_var.
function(slidingarm_run out_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    list(JOIN ARGN " " cmd)
    message(FATAL_ERROR "`${cmd}` exited with ${rc}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()
