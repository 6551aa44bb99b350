# Scenario files (JSON via QtCore), kept out of core/ so the core has no Qt.
add_library(slidingarm_io STATIC)
slidingarm_target_settings(slidingarm_io)
target_include_directories(slidingarm_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slidingarm_io PUBLIC slidingarm::core Qt6::Core)
target_sources(slidingarm_io PRIVATE
  io/AtomicFile.cpp
  io/JsonWriter.cpp
  io/ScenarioIo.cpp
  io/ScenarioJson.cpp
  io/ScenarioSchema.cpp
  io/TrajectoryCsv.cpp)

# The presets, embedded as :/scenarios/<name>.json. Through the target (an object
# library in a static build) the resources are registered without Q_INIT_RESOURCE.
set(SLIDINGARM_PRESETS paper-sine.json paper-square.json paper-table1.json)
list(TRANSFORM SLIDINGARM_PRESETS PREPEND ${PROJECT_SOURCE_DIR}/resources/scenarios/)
qt_add_resources(slidingarm_io slidingarm_presets
  PREFIX /scenarios
  BASE ${PROJECT_SOURCE_DIR}/resources/scenarios
  FILES ${SLIDINGARM_PRESETS})

# The headless command line; main.cpp only dispatches, one file per subcommand.
add_executable(slidingarm main.cpp
  cli/Application.cpp
  cli/CommandLine.cpp
  cli/CompareCommand.cpp
  cli/Interrupt.cpp
  cli/MetricsJson.cpp
  cli/PresetsCommand.cpp
  cli/RunCommand.cpp
  cli/Runner.cpp
  cli/SchemaCommand.cpp)
# `slidingarm bench` (app/bench/, docs/performance.md).
target_sources(slidingarm PRIVATE cli/BenchCommand.cpp bench/Benchmarks.cpp bench/Machine.cpp bench/Sampler.cpp)
slidingarm_target_settings(slidingarm)
target_include_directories(slidingarm PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slidingarm PRIVATE slidingarm_io slidingarm_ui Qt6::Widgets)
target_compile_definitions(slidingarm PRIVATE SLIDINGARM_VERSION="${PROJECT_VERSION}")
