# The Qt Widgets window: panels, charts, the simulation worker.
add_library(slidingarm_ui STATIC)
slidingarm_target_settings(slidingarm_ui)
set_target_properties(slidingarm_ui PROPERTIES AUTOMOC ON)
target_include_directories(slidingarm_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slidingarm_ui
  PUBLIC slidingarm::core Qt6::Widgets Qt6::Charts Qt6::Svg
  PRIVATE slidingarm_io)
# FFmpeg's libraries record clips of the window (ClipEncoder); ui/ alone uses them (and
# tests/ui, which reads the clips back: GLOBAL).
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET GLOBAL libavcodec libavformat libswscale libavutil)
target_link_libraries(slidingarm_ui PRIVATE PkgConfig::FFMPEG)
target_compile_definitions(slidingarm_ui PRIVATE SLIDINGARM_VERSION="${PROJECT_VERSION}")
target_sources(slidingarm_ui PRIVATE
  ArmView.cpp ArmView.h
  ChangeMarks.cpp ChangeMarks.h
  ChartExport.cpp ChartExport.h
  ChartGrid.cpp ChartGrid.h
  ChartExportDialog.cpp ChartExportDialog.h
  ChartOverlay.cpp ChartPanel.cpp ChartPanel.h
  ChoiceRow.cpp ChoiceRow.h
  ClipEncoder.cpp ClipEncoder.h
  ClipRecorder.cpp ClipRecorder.h
  ControlPanel.cpp ControlPanel.h
  Decimate.cpp Decimate.h
  DecimationCache.cpp DecimationCache.h
  Export.cpp Export.h
  FieldRow.cpp FieldRow.h
  FieldText.cpp FieldText.h
  FigureActions.cpp FigureActions.h
  FigureOptions.cpp FigureOptions.h
  FlowRow.cpp FlowRow.h
  FuzzyView.cpp FuzzyView.h
  GuiMain.cpp GuiMain.h
  GuiOptions.cpp GuiOptions.h
  HeatMapView.cpp HeatMapView.h
  HelpPages.cpp HelpPages.h
  LessonPanel.cpp LessonPanel.h
  Lessons.cpp Lessons.h
  MainActions.cpp MainActions.h
  MainRuns.cpp MainTimeline.cpp
  MainWindow.cpp MainWindow.h
  MarkItems.cpp MarkItems.h
  MainLessons.cpp MainRobustness.cpp MainTune.cpp
  NiceTicks.cpp NiceTicks.h
  NumberFormat.cpp NumberFormat.h
  ParamRow.cpp ParamRow.h
  PlotExport.cpp PlotExport.h
  PlotSamples.cpp PlotSamples.h
  Plot.h PlotCurves.cpp PlotCurves.h QtChartsPlot.cpp
  Presentation.cpp Presentation.h
  Profiling.cpp Profiling.h
  RecentRms.cpp RecentRms.h
  RobustnessMap.cpp RobustnessMap.h
  RunHistory.cpp RunHistory.h
  RunList.cpp RunList.h
  RunRecord.cpp RunRecord.h
  RunsPanel.cpp RunsPanel.h
  RunsTable.cpp RunsTable.h
  SavedSettings.cpp SavedSettings.h
  ScriptPlan.cpp ScriptPlan.h
  SampleBatch.h
  ScreenFit.cpp ScreenFit.h
  SectionBox.cpp SectionBox.h
  SliderScale.cpp SliderScale.h
  SpecFractionView.cpp SpecFractionView.h
  StatusLine.cpp StatusLine.h
  SteadyWidth.cpp SteadyWidth.h
  SweepFigures.cpp SweepFigures.h
  Timeline.cpp Timeline.h
  TunePanel.cpp TunePanel.h
  SimulationThread.cpp SimulationThread.h
  SimulationWorker.cpp SimulationWorker.h
  WorkerCommands.cpp WorkerCommands.h
  BatchPublisher.cpp BatchPublisher.h
  CatchUpWatch.cpp CatchUpWatch.h)

# The application icon, from the packaging's scalable source, for the window and About.
qt_add_resources(slidingarm_ui "ui_icons"
  PREFIX "/icons"
  BASE "${PROJECT_SOURCE_DIR}/packaging/icons/hicolor/scalable/apps"
  FILES "${PROJECT_SOURCE_DIR}/packaging/icons/hicolor/scalable/apps/io.github.slidingarm.slidingarm.svg")

# The user guide of Help > User guide: docs/window.md itself, so the two cannot differ.
qt_add_resources(slidingarm_ui "ui_help"
  PREFIX "/help"
  BASE "${PROJECT_SOURCE_DIR}/docs"
  FILES "${PROJECT_SOURCE_DIR}/docs/window.md")
