# ui/ is the include root of its rooms: a file names a header by its room, as
# "plot/ChartPanel.h". The rooms, from the ground up (tests/architecture checks the order;
# docs/architecture.md draws it): plot, worker < settings, runs, views < export, tools < window.

# The charts and figures: Qt Charts, decimation, the image writers. The headless commands
# (`run --plots`, `sweep --plots`) link this library alone, not the window.
add_library(slidingarm_plot STATIC)
slidingarm_target_settings(slidingarm_plot)
set_target_properties(slidingarm_plot PROPERTIES AUTOMOC ON)
target_include_directories(slidingarm_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slidingarm_plot
  PUBLIC slidingarm::core Qt6::Widgets Qt6::Charts Qt6::Svg
  PRIVATE slidingarm_io)
target_compile_definitions(slidingarm_plot PRIVATE SLIDINGARM_VERSION="${PROJECT_VERSION}")
target_sources(slidingarm_plot PRIVATE
  plot/ChartGrid.cpp plot/ChartGrid.h plot/ChartOverlay.cpp
  plot/ChartPanel.cpp plot/ChartPanel.h plot/Decimate.cpp plot/Decimate.h
  plot/DecimationCache.cpp plot/DecimationCache.h plot/FigureImage.cpp plot/FigureImage.h
  plot/HeatMapView.cpp plot/HeatMapView.h plot/MarkItems.cpp plot/MarkItems.h
  plot/NiceTicks.cpp plot/NiceTicks.h plot/Palette.h plot/Plot.h plot/PlotCurves.cpp plot/PlotCurves.h
  plot/PlotExport.cpp plot/PlotExport.h plot/PlotSamples.cpp plot/PlotSamples.h
  plot/QtChartsPlot.cpp plot/SpecFractionView.cpp plot/SpecFractionView.h
  plot/WrappedLegend.cpp plot/WrappedLegend.h
  plot/SweepFigures.cpp plot/SweepFigures.h
  plot/FieldWords.cpp plot/FieldWords.h)

# The Qt Widgets window in its rooms: the simulation worker, the settings, the runs, the
# arm's views, figures and clips, the tools (map, tuner, lessons, help), the window itself.
add_library(slidingarm_ui STATIC)
slidingarm_target_settings(slidingarm_ui)
set_target_properties(slidingarm_ui PROPERTIES AUTOMOC ON)
target_link_libraries(slidingarm_ui
  PUBLIC slidingarm_plot slidingarm::core Qt6::Widgets Qt6::Charts Qt6::Svg
  PRIVATE slidingarm_io Qt6::Concurrent)
# FFmpeg's libraries record clips of the window (export/ClipEncoder); the window alone
# uses them (and tests/ui, which reads the clips back: GLOBAL).
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET GLOBAL libavcodec libavformat libswscale libavutil)
target_link_libraries(slidingarm_ui PRIVATE PkgConfig::FFMPEG)
target_compile_definitions(slidingarm_ui PRIVATE SLIDINGARM_VERSION="${PROJECT_VERSION}")
target_sources(slidingarm_ui PRIVATE
  worker/BatchPublisher.cpp worker/BatchPublisher.h
  worker/CatchUpWatch.cpp worker/CatchUpWatch.h worker/SampleBatch.h
  worker/SimulationThread.cpp worker/SimulationThread.h
  worker/SimulationWorker.cpp worker/SimulationWorker.h
  worker/WorkerCommands.cpp worker/WorkerCommands.h
  settings/ChoiceRow.cpp settings/ChoiceRow.h settings/ControlPanel.cpp settings/ControlPanel.h
  settings/FieldRow.cpp settings/FieldRow.h settings/FieldText.cpp settings/FieldText.h
  settings/NumberFormat.cpp settings/NumberFormat.h settings/ParamRow.cpp settings/ParamRow.h
  settings/SectionBox.cpp settings/SectionBox.h settings/SliderScale.cpp settings/SliderScale.h
  runs/ChangeMarks.cpp runs/ChangeMarks.h runs/FlowRow.cpp runs/FlowRow.h runs/FrozenColumn.cpp runs/FrozenColumn.h
  runs/RecentRms.cpp runs/RecentRms.h runs/RunHistory.cpp runs/RunHistory.h
  runs/RunList.cpp runs/RunList.h runs/RunNames.cpp runs/RunNames.h
  runs/RunRecord.cpp runs/RunRecord.h
  runs/RunsPanel.cpp runs/RunsPanel.h runs/RunsTable.cpp runs/RunsTable.h
  runs/Timeline.cpp runs/Timeline.h
  views/ArmView.cpp views/ArmView.h views/FuzzyView.cpp views/FuzzyView.h
  export/ChartExport.cpp export/ChartExport.h
  export/ChartExportDialog.cpp export/ChartExportDialog.h
  export/ClipEncoder.cpp export/ClipEncoder.h export/ClipRecorder.cpp export/ClipRecorder.h
  export/FigureActions.cpp export/FigureActions.h
  export/FigureOptions.cpp export/FigureOptions.h export/RunCsv.cpp export/RunCsv.h
  tools/BackgroundJob.cpp tools/BackgroundJob.h
  tools/HelpPages.cpp tools/HelpPages.h tools/LessonPanel.cpp tools/LessonPanel.h
  tools/Lessons.cpp tools/Lessons.h tools/RobustnessMap.cpp tools/RobustnessMap.h
  tools/TunePanel.cpp tools/TunePanel.h
  tools/StudyFolder.cpp tools/StudyFolder.h tools/StudyPanel.cpp tools/StudyPanel.h
  window/GuiMain.cpp window/GuiMain.h window/GuiOptions.cpp window/GuiOptions.h
  window/MainActions.cpp window/MainActions.h window/MainLessons.cpp window/MainRobustness.cpp
  window/MainRuns.cpp window/MainTimeline.cpp window/MainTune.cpp
  window/MainStudy.cpp
  window/MainWindow.cpp window/MainWindow.h window/Presentation.cpp window/Presentation.h
  window/Profiling.cpp window/Profiling.h window/SavedSettings.cpp window/SavedSettings.h
  window/PaceMeter.cpp window/PaceMeter.h window/ScreenFit.cpp window/ScreenFit.h window/ScriptPlan.cpp window/ScriptPlan.h
  window/StatusLine.cpp window/StatusLine.h window/SteadyWidth.cpp window/SteadyWidth.h)

# The application icon, from the packaging's scalable source, for the window and About.
qt_add_resources(slidingarm_ui "ui_icons"
  PREFIX "/icons"
  BASE "${PROJECT_SOURCE_DIR}/packaging/icons/hicolor/scalable/apps"
  FILES "${PROJECT_SOURCE_DIR}/packaging/icons/hicolor/scalable/apps/io.github.slidingarm.slidingarm.svg")

# The user guide of Help > User guide (F1): docs/guide.md itself, written for a lecturer
# and a student (docs/window.md is the developers' page).
qt_add_resources(slidingarm_ui "ui_help"
  PREFIX "/help"
  BASE "${PROJECT_SOURCE_DIR}/docs"
  FILES "${PROJECT_SOURCE_DIR}/docs/guide.md")
