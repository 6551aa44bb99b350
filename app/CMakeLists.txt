# The headless commands (one file per subcommand) and the bench, as a library so the
# command-line fuzzer drives the same parsers; main.cpp only dispatches.
add_library(slidingarm_cli STATIC
  cli/Application.cpp
  cli/CommandLine.cpp
  cli/CommandOutputs.cpp
  cli/CompareCommand.cpp
  cli/MetricsJson.cpp
  cli/PresetsCommand.cpp
  cli/ProgressLine.cpp
  cli/RunCommand.cpp
  cli/SchemaCommand.cpp
  cli/SweepCommand.cpp
  cli/SweepFiles.cpp
  cli/SweepMerge.cpp
  cli/SweepPlanOptions.cpp
  cli/SweepReport.cpp
  cli/StudyCommand.cpp
  cli/StudyOptions.cpp
  cli/StudyFigure.cpp
  cli/StudyFiles.cpp
  cli/StudyReport.cpp
  cli/TuneCommand.cpp
  cli/TuneFiles.cpp
  cli/TuneOutput.cpp
  cli/TuneReport.cpp
  # `slidingarm bench` (app/bench/, docs/performance.md)
  cli/BenchCommand.cpp
  bench/Benchmarks.cpp
  bench/Machine.cpp
  bench/Sampler.cpp)
slidingarm_target_settings(slidingarm_cli)
target_include_directories(slidingarm_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The charts of `run --plots` and `sweep --plots` come from the plot library; the
# commands link no part of the window.
target_link_libraries(slidingarm_cli PUBLIC slidingarm_io slidingarm_plot Qt6::Widgets)
target_compile_definitions(slidingarm_cli PUBLIC SLIDINGARM_VERSION="${PROJECT_VERSION}")

add_executable(slidingarm main.cpp)
slidingarm_target_settings(slidingarm)
target_link_libraries(slidingarm PRIVATE slidingarm_cli slidingarm_ui)
