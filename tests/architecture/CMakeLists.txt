# The folders are layers (README, Architecture): no include points up or sideways.
add_test(NAME architecture_layers
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckLayers.cmake)
set_tests_properties(architecture_layers PROPERTIES LABELS architecture)
