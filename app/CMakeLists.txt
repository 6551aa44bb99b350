# The headless command line; main.cpp only dispatches, one file per subcommand.
add_executable(slidingarm main.cpp
  cli/Application.cpp
  cli/CommandLine.cpp
  cli/CompareCommand.cpp
  cli/MetricsJson.cpp
  cli/PresetsCommand.cpp
  cli/RunCommand.cpp
  cli/SchemaCommand.cpp)
# `slidingarm bench` (app/bench/, docs/performance.md).
target_sources(slidingarm PRIVATE cli/BenchCommand.cpp bench/Benchmarks.cpp bench/Machine.cpp bench/Sampler.cpp)
slidingarm_target_settings(slidingarm)
target_include_directories(slidingarm PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slidingarm PRIVATE slidingarm_io slidingarm_ui Qt6::Widgets)
target_compile_definitions(slidingarm PRIVATE SLIDINGARM_VERSION="${PROJECT_VERSION}")
