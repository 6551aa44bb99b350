# The non-GUI Qt layer: scenario files, CSV, atomic writes (Qt Core only). Below ui/
# and app/, above core/.
add_library(slidingarm_io STATIC)
slidingarm_target_settings(slidingarm_io)
target_include_directories(slidingarm_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slidingarm_io PUBLIC slidingarm::core Qt6::Core)
# RapidJSON (header-only): its SAX reader is strict RFC 8259 and shows every key.
find_package(RapidJSON 1.1 CONFIG REQUIRED)
target_include_directories(slidingarm_io SYSTEM PRIVATE ${RAPIDJSON_INCLUDE_DIRS})
target_sources(slidingarm_io PRIVATE
  AtomicFile.cpp
  ExportRecord.cpp
  JsonWriter.cpp
  OptionText.cpp
  OutputPath.cpp
  ScenarioIo.cpp
  ScenarioJson.cpp
  ScenarioSchema.cpp
  StagedFiles.cpp
  StreamedFile.cpp
  SweepCsv.cpp
  StrictJson.cpp
  TrajectoryCsv.cpp)

# The presets, embedded as :/scenarios/<name>.json. Through the target (an object
# library in a static build) the resources are registered without Q_INIT_RESOURCE.
set(SLIDINGARM_PRESETS lab-arm.json paper-sine.json paper-square.json paper-table1.json)
list(TRANSFORM SLIDINGARM_PRESETS PREPEND ${PROJECT_SOURCE_DIR}/resources/scenarios/)
qt_add_resources(slidingarm_io slidingarm_presets
  PREFIX /scenarios
  BASE ${PROJECT_SOURCE_DIR}/resources/scenarios
  FILES ${SLIDINGARM_PRESETS})

if(SLIDINGARM_ASAN)
  # RapidJSON 1.1.0 (Debian 12) adds to its parse stack's pointer while it is still null,
  # before the stack's first allocation (internal/stack.h:117), which UBSan reports as
  # pointer-overflow on the first key of any document; later releases compare sizes
  # instead. Only that check, only in the one file that includes RapidJSON.
  set_source_files_properties(StrictJson.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=pointer-overflow)
endif()
