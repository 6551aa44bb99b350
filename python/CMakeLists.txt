# `import slidingarm`: the core from Python (pybind11). The module is the core's own code
# paths behind a thin binding (module/), and a Python package (slidingarm/) that shapes
# what it returns; docs/python.md describes it.
# Debian's interpreter (python3-dev, python3-numpy), not one found earlier on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)
set(SLIDINGARM_PYTHON_INTERPRETER ${Python3_EXECUTABLE} CACHE INTERNAL "the module's interpreter")
# A shared module takes only position-independent code: the core and io are built so for
# every target (-fno-semantic-interposition keeps the core's calls inlined as before).
set_target_properties(slidingarm_core slidingarm_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(slidingarm_core PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-semantic-interposition>)

pybind11_add_module(slidingarm_python MODULE NO_EXTRAS
  module/Module.cpp
  module/PyLaw.cpp module/PyLaw.h
  module/PyRun.cpp module/PyRun.h
  module/PyScenario.cpp module/PyScenario.h
  module/PySweep.cpp module/PySweep.h
  module/PyStudy.cpp module/PyStudy.h
  module/PyTune.cpp module/PyTune.h)
# NO_EXTRAS: no link-time optimization, so the core runs as the command line builds it.
slidingarm_target_settings(slidingarm_python)
target_link_libraries(slidingarm_python PRIVATE slidingarm_io)
# The extension is slidingarm/_core*.so beside the package's Python files in the build
# tree, so that PYTHONPATH=<build>/python imports the package as installed.
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/slidingarm)
set_target_properties(slidingarm_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${package_dir})
foreach(f __init__.py)
  configure_file(slidingarm/${f} ${package_dir}/${f} COPYONLY)
endforeach()

# Installed into the .deb beside the program, where Debian's python3 finds modules: one
# package keeps the module and the program at the same version, the same core. Python
# and NumPy are recommended there, not required, so the window needs neither.
set(SLIDINGARM_PYTHON_DIR lib/python3/dist-packages/slidingarm CACHE INTERNAL "")
install(TARGETS slidingarm_python LIBRARY DESTINATION ${SLIDINGARM_PYTHON_DIR})
install(FILES slidingarm/__init__.py DESTINATION ${SLIDINGARM_PYTHON_DIR})
