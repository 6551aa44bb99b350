# tests of ui/ (offscreen; every Qt warning fails a test)
slidingarm_add_test(test_ui_window SOURCES test_window.cpp
  LIBS slidingarm_ui slidingarm_io Qt6::Svg LABELS ui)
slidingarm_add_test(test_ui_decimate SOURCES test_decimate.cpp
  LIBS slidingarm_ui LABELS ui)
slidingarm_add_test(test_ui_charts SOURCES test_charts.cpp
  LIBS slidingarm_ui LABELS ui)
slidingarm_add_test(test_ui_plot_samples SOURCES test_plot_samples.cpp
  LIBS slidingarm_ui LABELS ui)
slidingarm_add_test(test_ui_control_panel SOURCES test_control_panel.cpp
  LIBS slidingarm_ui LABELS ui)
slidingarm_add_test(test_ui_worker SOURCES test_worker.cpp
  LIBS slidingarm_ui LABELS ui)
slidingarm_add_test(test_ui_gui_options SOURCES test_gui_options.cpp
  LIBS slidingarm_ui LABELS ui)
slidingarm_add_test(test_ui_slider_scale SOURCES test_slider_scale.cpp
  LIBS slidingarm_ui LABELS ui)
