# The Qt Widgets window: panels, charts, the simulation worker.
add_library(slidingarm_ui STATIC)
slidingarm_target_settings(slidingarm_ui)
target_include_directories(slidingarm_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slidingarm_ui
  PUBLIC slidingarm::core Qt6::Widgets Qt6::Charts Qt6::Svg
  PRIVATE slidingarm_io)
target_sources(slidingarm_ui PRIVATE UiPlaceholder.cpp)
