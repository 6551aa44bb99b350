find_package(Qt6 6.4 REQUIRED COMPONENTS Core Test)
set(CMAKE_AUTOMOC ON)

add_library(slidingarm_test_support INTERFACE)
target_include_directories(slidingarm_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)

# slidingarm_add_test(<name> SOURCES <files...> [LIBS <targets...>] [LABELS <labels...>])
# One QtTest executable registered with CTest, run offscreen.
function(slidingarm_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  slidingarm_target_settings(${name})
  target_link_libraries(${name} PRIVATE Qt6::Test slidingarm_test_support ${ARG_LIBS})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_FATAL_WARNINGS=0"
    TIMEOUT ${ARG_TIMEOUT}
    LABELS "${ARG_LABELS}")
endfunction()

add_subdirectory(architecture)
add_subdirectory(core)
add_subdirectory(deps)
if(SLIDINGARM_BUILD_APP)
  add_subdirectory(app)
  add_subdirectory(ui)
  add_subdirectory(packaging)
  add_subdirectory(python)
endif()
if(SLIDINGARM_BUILD_APP)
  add_subdirectory(reliability)
  if(SLIDINGARM_FUZZ)
    add_subdirectory(fuzz)
  endif()
endif()
