# Scenario files (JSON via QtCore), kept out of core/ so the core has no Qt.
add_library(slidingarm_io STATIC)
slidingarm_target_settings(slidingarm_io)
target_include_directories(slidingarm_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slidingarm_io PUBLIC slidingarm::core Qt6::Core)
target_sources(slidingarm_io PRIVATE io/IoPlaceholder.cpp)

add_executable(slidingarm main.cpp)
slidingarm_target_settings(slidingarm)
target_link_libraries(slidingarm PRIVATE slidingarm_io slidingarm_ui Qt6::Widgets)
target_compile_definitions(slidingarm PRIVATE SLIDINGARM_VERSION="${PROJECT_VERSION}")
