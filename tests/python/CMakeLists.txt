# `import slidingarm` (python/) against the command line, with pytest (Debian's
# python3-pytest; scripts/deps.sh --test installs it).
add_test(NAME python_api
  COMMAND ${SLIDINGARM_PYTHON_INTERPRETER} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_api PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SLIDINGARM=$<TARGET_FILE:slidingarm>"
  LABELS python TIMEOUT 300)
