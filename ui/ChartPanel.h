#pragma once
/// @file ChartPanel.h
/// The charts of a run: positions with references, errors, torques, sliding
/// variables S and the phase plane, in a grid. The window and `run --plots` share it.

#include <QWidget>
#include <memory>
#include <span>
#include <vector>

#include "Plot.h"
#include "control/ControlParams.h"
#include "sim/Sample.h"

class QPainter;

namespace sa::ui {

class ChartPanel : public QWidget {
    Q_OBJECT
  public:
    /// State, the last, is the running law's own state (Controller::stateNorm); it shows
    /// beside the positions only for a law that has one. Exports draw the five before it.
    enum Chart { Positions, Errors, Torques, Sliding, Phase, State, ChartCount };

    explicit ChartPanel(QWidget* parent = nullptr);
    ~ChartPanel() override;

    /// Shows the samples with t in [t0, t1] (the scrolling window, or a whole
    /// run), decimated to about two points per pixel column. One replace() per series.
    void showSamples(std::span<const Sample> samples, double t0, double t1);
    void clear();
    /// The running law and its gains: the phase plane draws its surface S = 0, the S
    /// chart its boundary layer ±φ (for the switching functions that have one).
    void setLaw(const ControlParams& p);
    /// Shows the State chart, titled with what the state is (ControllerEntry::stateName),
    /// or hides it for an empty name.
    void setStateName(const QString& name);
    [[nodiscard]] bool showsState() const { return !stateName_.isEmpty(); }
    /// Every chart's text, px, and curve width, px (Plot::setStyle).
    void setStyle(double textPixels, double lineWidth);
    /// Hands every chart's queued changes to its widget now, so that a synchronous
    /// paint right after draws them (the window's timed frames).
    void flushChanges();

    [[nodiscard]] Plot& plot(Chart c) const { return *plots_.at(c); }
    /// File-name stem of a chart, e.g. "positions".
    [[nodiscard]] static const char* stem(Chart c);
    /// Total points currently shown, over every series of every chart.
    [[nodiscard]] qsizetype totalPoints() const;

    /// Draws the whole grid (exports of the window's charts).
    void renderAll(QPainter& p, const QRect& target);

  private:
    std::vector<std::unique_ptr<Plot>> plots_;
    QString stateName_;
    ControlParams law_;
};

}  // namespace sa::ui
