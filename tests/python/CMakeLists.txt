# `import slidingarm` (python/) against the command line, with pytest (Debian's
# python3-pytest; scripts/deps.sh --test installs it).
add_test(NAME python_api
  COMMAND ${SLIDINGARM_PYTHON_INTERPRETER} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_api PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SLIDINGARM=$<TARGET_FILE:slidingarm>"
  LABELS python TIMEOUT 300)

# A real client: the notebook of docs/notebooks run end to end in an ipykernel by nbclient
# (Debian's python3-nbclient, python3-ipykernel, python3-matplotlib).
add_test(NAME python_notebook
  COMMAND ${SLIDINGARM_PYTHON_INTERPRETER} ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.py
          ${PROJECT_SOURCE_DIR}/docs/notebooks/slidingarm.ipynb)
set_tests_properties(python_notebook PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
  LABELS python TIMEOUT 300)
