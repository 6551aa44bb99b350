# tests of ui/ (offscreen; every Qt warning fails a test). The plot room's tests link the
# plot library alone, as the headless commands do: it stands without the window.
slidingarm_add_test(test_ui_window SOURCES test_window.cpp
  LIBS slidingarm_ui slidingarm_io Qt6::Svg LABELS ui)
slidingarm_add_test(test_ui_decimate SOURCES test_decimate.cpp
  LIBS slidingarm_plot LABELS ui)
slidingarm_add_test(test_ui_chart_grid SOURCES test_chart_grid.cpp
  LIBS slidingarm_plot LABELS ui)
slidingarm_add_test(test_ui_charts SOURCES test_charts.cpp
  LIBS slidingarm_plot LABELS ui)
slidingarm_add_test(test_ui_plot_samples SOURCES test_plot_samples.cpp
  LIBS slidingarm_plot LABELS ui)
slidingarm_add_test(test_ui_control_panel SOURCES test_control_panel.cpp
  LIBS slidingarm_ui LABELS ui)
slidingarm_add_test(test_ui_worker SOURCES test_worker.cpp
  LIBS slidingarm_ui LABELS ui)
slidingarm_add_test(test_ui_worker_commands SOURCES test_worker_commands.cpp
  LIBS slidingarm_ui LABELS ui)
slidingarm_add_test(test_ui_gui_options SOURCES test_gui_options.cpp
  LIBS slidingarm_ui LABELS ui)
slidingarm_add_test(test_ui_chart_labels SOURCES test_chart_labels.cpp AxisLabels.h
  LIBS slidingarm_plot slidingarm_io LABELS ui)
slidingarm_add_test(test_ui_nice_ticks SOURCES test_nice_ticks.cpp
  LIBS slidingarm_plot LABELS ui)
# The window on a 1280 × 720 screen, and on 1920 × 1080 at scale 1.5 (the same logical size).
slidingarm_add_test(test_ui_window_fit SOURCES test_window_fit.cpp AxisLabels.h OffscreenScreen.h
  LIBS slidingarm_ui slidingarm_io LABELS ui)
add_test(NAME test_ui_window_fit_scaled COMMAND test_ui_window_fit 1920x1080@1.5)
set_tests_properties(test_ui_window_fit_scaled PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_FATAL_WARNINGS=0" TIMEOUT 300 LABELS ui)
slidingarm_add_test(test_ui_presentation SOURCES test_presentation.cpp AxisLabels.h OffscreenScreen.h
  LIBS slidingarm_ui slidingarm_io LABELS ui)
slidingarm_add_test(test_ui_recent_rms SOURCES test_recent_rms.cpp
  LIBS slidingarm_ui LABELS ui)
slidingarm_add_test(test_ui_slider_scale SOURCES test_slider_scale.cpp
  LIBS slidingarm_ui LABELS ui)
# Several runs side by side: the Runs table, the overlay, removing and adding runs.
slidingarm_add_test(test_ui_runs SOURCES test_runs.cpp LIBS slidingarm_ui slidingarm_io LABELS ui)
# The Runs table with long names at 1280 x 720: a frozen name column.
slidingarm_add_test(test_ui_runs_table SOURCES test_runs_table.cpp OffscreenScreen.h
  LIBS slidingarm_ui LABELS ui)
# The status bar's real-time factor.
slidingarm_add_test(test_ui_pace SOURCES test_pace.cpp LIBS slidingarm_ui LABELS ui)
# All controllers over runs with a history: Replace, Add beside or Cancel.
slidingarm_add_test(test_ui_all_controllers SOURCES test_all_controllers.cpp
  LIBS slidingarm_ui LABELS ui)
slidingarm_add_test(test_ui_sweep_figures SOURCES test_sweep_figures.cpp
  LIBS slidingarm_plot slidingarm_io LABELS ui)
slidingarm_add_test(test_ui_robustness_map SOURCES test_robustness_map.cpp
  LIBS slidingarm_ui slidingarm_io LABELS ui)
slidingarm_add_test(test_ui_help_pages SOURCES test_help_pages.cpp
  LIBS slidingarm_ui slidingarm_io LABELS ui)
target_compile_definitions(test_ui_help_pages PRIVATE SLIDINGARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
slidingarm_add_test(test_ui_change_marks SOURCES test_change_marks.cpp
  LIBS slidingarm_ui LABELS ui)
slidingarm_add_test(test_ui_lessons SOURCES test_lessons.cpp
  LIBS slidingarm_ui LABELS ui)
slidingarm_add_test(test_ui_tune_panel SOURCES test_tune_panel.cpp
  LIBS slidingarm_ui LABELS ui)
# The Study panel on a study the program makes.
slidingarm_add_test(test_ui_study_panel SOURCES test_ui_study_panel.cpp
  LIBS slidingarm_ui slidingarm_io LABELS ui)
add_dependencies(test_ui_study_panel slidingarm)
target_compile_definitions(test_ui_study_panel PRIVATE SLIDINGARM_EXE="$<TARGET_FILE:slidingarm>")
slidingarm_add_test(test_ui_background_job SOURCES test_background_job.cpp
  LIBS slidingarm_ui LABELS ui)
# Clips of the window (ClipRecorder, `gui --record`), read back with FFmpeg's libraries.
slidingarm_add_test(test_ui_clip SOURCES test_clip.cpp
  LIBS slidingarm_ui slidingarm_io PkgConfig::FFMPEG LABELS ui TIMEOUT 600)
add_dependencies(test_ui_clip slidingarm)
target_compile_definitions(test_ui_clip PRIVATE SLIDINGARM_EXE="$<TARGET_FILE:slidingarm>")
# Charts as figures at a size and resolution, with the record of what made them.
slidingarm_add_test(test_ui_chart_export SOURCES test_chart_export.cpp
  LIBS slidingarm_ui slidingarm_io Qt6::Svg LABELS ui)
# Presentation mode on a 1280 × 720 projector and on 1920 × 1080.
slidingarm_add_test(test_ui_presentation_fit SOURCES test_presentation_fit.cpp AxisLabels.h OffscreenScreen.h
  LIBS slidingarm_ui slidingarm_io LABELS ui)
add_test(NAME test_ui_presentation_fit_hd COMMAND test_ui_presentation_fit 1920x1080)
set_tests_properties(test_ui_presentation_fit_hd PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_FATAL_WARNINGS=0" TIMEOUT 300 LABELS ui)
# The arm view's torque labels clear of the arms at several poses.
slidingarm_add_test(test_ui_arm_view SOURCES test_arm_view.cpp LIBS slidingarm_ui LABELS ui)
slidingarm_add_test(test_ui_fuzzy_view SOURCES test_fuzzy_view.cpp LIBS slidingarm_ui LABELS ui)
