#pragma once
/// @file FigureActions.h
/// File > Export charts… (ChartExportDialog) and File > Record clip… / Stop recording,
/// with the recording's indicator in the status bar.

#include <QObject>

#include "export/ChartExport.h"

class QAction;
class QLabel;
class QMenu;

namespace sa::ui {

class ClipRecorder;
class FigureScene;

class FigureActions : public QObject {
    Q_OBJECT
  public:
    /// Adds its actions to the File menu.
    /// Adds Export charts and Record clip to file, acting on scene (a child of its widget).
    FigureActions(FigureScene& scene, QMenu* file);

    [[nodiscard]] ClipRecorder& recorder() const { return *recorder_; }

    /// Opens the export dialog; on Export, writes and names the files written.
    void exportCharts();
    /// Asks for a file and an area and starts a clip, or stops the one recording.
    void toggleRecording();

  private:
    void showRecording();

    FigureScene& scene_;
    ClipRecorder* recorder_ = nullptr;
    QAction* record_ = nullptr;
    QLabel* indicator_ = nullptr;
    ChartExportOptions last_;
};

}  // namespace sa::ui
