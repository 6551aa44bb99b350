#pragma once
/// @file FigureScene.h
/// What the figures and clips take of the window, and no more: the widget they draw and
/// film, the charts and runs they record, and a hook after each batch.

#include <functional>

class QObject;
class QStatusBar;
class QWidget;

namespace sa::ui {

class ChartPanel;
class RunList;

class FigureScene {
  public:
    /// The top-level widget: its backing store and paints give a clip's frames, and it is
    /// the parent of the figures' dialogs.
    [[nodiscard]] virtual QWidget& sceneWidget() = 0;
    /// The arm and the charts (a clip's Area::View); nullptr for the whole widget.
    [[nodiscard]] virtual QWidget* sceneView() const = 0;
    /// Where a finished figure or clip is said.
    [[nodiscard]] virtual QStatusBar* sceneStatus() const = 0;
    [[nodiscard]] virtual ChartPanel& charts() const = 0;
    [[nodiscard]] virtual const RunList& runs() const = 0;
    [[nodiscard]] virtual double simTime() const = 0;
    /// Brings the charts and views up to date now; false when nothing had changed.
    virtual bool refreshFrame() = 0;
    /// Calls take(simTime) after each batch the window takes in, while receiver lives.
    virtual void onBatchTaken(QObject* receiver, std::function<void(double)> take) = 0;

  protected:
    ~FigureScene() = default;
};

}  // namespace sa::ui
