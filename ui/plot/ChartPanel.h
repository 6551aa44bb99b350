#pragma once
/// @file ChartPanel.h
/// The charts of a run: positions with references, errors, torques, sliding
/// variables S and the phase plane, in a grid. The window and `run --plots` share it.

#include <QStringList>
#include <QWidget>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "control/ControlParams.h"
#include "plot/ChartGrid.h"
#include "plot/DecimationCache.h"
#include "plot/Plot.h"
#include "sim/Sample.h"

namespace sa::ui {

/// One run's samples for an overlay frame, in its colour, named in the legend.
struct RunCurves {
    std::span<const Sample> samples;  ///< those of the time window and after
    QColor colour;
    QString name;
    /// The run's whole record, its generation (DecimationCache::decimate; 0 for none) and its
    /// id, when the window draws it: the charts then keep its decimated columns from frame to
    /// frame instead of reading the window's samples again.
    std::span<const Sample> whole = {};
    std::uint64_t generation = 0;
    int id = 0;
};

class ChartPanel : public QWidget {
    Q_OBJECT
  public:
    /// State, the last, is the running law's own state (Controller::stateNorm); it shows
    /// beside the positions only for a law that has one. Exports draw the five before it.
    enum Chart { Positions, Errors, Torques, Sliding, Phase, State, ChartCount };

    /// Runs an overlay frame draws at most (RunSet::kMaxRuns).
    static constexpr int kMaxRuns = 8;

    explicit ChartPanel(QWidget* parent = nullptr);
    ~ChartPanel() override;

    /// Shows the samples with t in [t0, t1] (the scrolling window, or a whole
    /// run), decimated to about two points per pixel column. One replace() per series.
    void showSamples(std::span<const Sample> samples, double t0, double t1);
    /// The same for one run of the window (its decimation kept between frames).
    void showRun(const RunCurves& run, double t0, double t1);
    /// Overlays several runs, each in its colour, joint 1 solid and joint 2 dashed, with
    /// a legend by run on the positions chart and the first run's reference dotted. With
    /// one run (or none) it is showSamples() of that run, in the joints' colours.
    /// The last run is the selected one, drawn over the others: the band ±φ of setLaw()
    /// is filled and edged in its colour.
    void showRuns(std::span<const RunCurves> runs, double t0, double t1);
    /// Marks moments on every time chart (the changes of settings), each a dotted line
    /// whose text shows on hover; the phase plane has no time axis and none.
    void setMarks(std::span<const PlotMark> marks);
    /// A vertical cursor at time t in every time chart (the timeline's); NaN for none.
    void setCursor(double t);
    [[nodiscard]] double cursor() const { return cursor_; }
    /// True while the last frame overlaid several runs.
    [[nodiscard]] bool overlays() const { return overlay_; }
    /// The series of run slot k, joint j (0 or 1) on chart c, in overlay frames.
    [[nodiscard]] int overlaySeries(Chart c, int k, int j) const;
    void clear();
    /// The running law and its gains (the selected run's): the phase plane draws its
    /// surface S = 0, the S chart its boundary layer ±φ (for the switching functions that
    /// have one), for one run and over several.
    void setLaw(const ControlParams& p);
    /// Shows the State chart, titled with what the state is (ControllerEntry::stateName),
    /// or hides it for an empty name.
    void setStateName(const QString& name);
    [[nodiscard]] bool showsState() const { return !stateName_.isEmpty(); }
    /// For a figure of k pixels per layout pixel (k ≥ 1): each curve decimated to k times
    /// the points its chart's width gives live, and every run of an overlay as many (live,
    /// they share them). Charts on screen never call it.
    void setFigureDetail(double k);
    /// Every chart's text, px, and curve width, px (Plot::setStyle).
    void setStyle(double textPixels, double lineWidth);
    /// Hands every chart's queued changes to its widget now, so that a synchronous
    /// paint right after draws them (the window's timed frames).
    void flushChanges();

    /// Whether the reader wants chart c (View → Charts); a chart wanted last comes first
    /// when there is room for fewer than are wanted. All are wanted at first.
    void setWanted(Chart c, bool on);
    [[nodiscard]] bool wanted(Chart c) const { return wanted_.at(c); }
    /// On: show only the charts that rows of their least height hold in the panel's
    /// height (presentation mode), the most recently wanted first, and let the panel be
    /// as short as one row. Off: every wanted chart, and room for them all.
    void setFitRows(bool on);
    [[nodiscard]] bool fitsRows() const { return fitRows_; }
    /// Whether chart c is in the grid now.
    [[nodiscard]] bool shown(Chart c) const;
    /// Wanted charts the panel had no room for, in the order they would come back.
    [[nodiscard]] std::vector<Chart> crowdedOut() const;
    [[nodiscard]] QSize minimumSizeHint() const override;

    [[nodiscard]] Plot& plot(Chart c) const { return *plots_.at(c); }
    /// File-name stem of a chart, e.g. "positions".
    [[nodiscard]] static const char* stem(Chart c);
    /// Total points currently shown, over every series of every chart.
    [[nodiscard]] qsizetype totalPoints() const;

  signals:
    /// The charts in the grid changed (setWanted, setFitRows, a resize or the law's state).
    void shownChanged();

  protected:
    void resizeEvent(QResizeEvent* e) override;

  private:
    // Places the shown charts in the grid again, when they or their cells change.
    void relayout();
    // Keys of a run's decimation caches: a chart's index for an overlay's two joints,
    // these for one run's curves and the overlay's reference.
    enum CacheKey { kPositionsKey = ChartCount, kSmallKey, kStateKey, kReferenceKey };
    // The min/max curves of the run's values (Decimate.h), from the run's cache under
    // `key` when it brings its history.
    std::vector<QList<QPointF>> minMax(const RunCurves& run, int key,
                                       std::span<const SampleValue> values, double t0, double t1,
                                       int columns);
    // Forgets the caches of runs not drawn in this frame.
    void keepCaches(std::span<const RunCurves> runs);
    // Restyles the charts for one run or for an overlay of these runs.
    void styleFor(std::span<const RunCurves> runs);
    // The series of the guides: ±φ on the S chart, S = 0 on the phase plane.
    static constexpr int kGuideSeries = 2;
    // The selected run's boundary layer ±φ on the S chart over [t0, t1] (none for a law
    // or a switching function without one), and its surface S = 0 within the phase
    // plane's ranges r: drawn for one run and over an overlay alike.
    [[nodiscard]] QList<QPointF> boundaryBand(double t0, double t1) const;
    [[nodiscard]] bool hasBoundaryLayer() const;
    // The S chart's band ±φ, filled and edged in colour (the guides' edge series), or none.
    void showBand(const QColor& colour);
    [[nodiscard]] QList<QPointF> surface(const AxisRanges& r) const;
    // The cursor's line on chart c within the y range r.
    void addCursor(std::vector<QList<QPointF>>& curves, int c, const AxisRanges& r) const;

    std::vector<std::unique_ptr<Plot>> plots_;
    std::map<std::pair<int, int>, DecimationCache> caches_;  // by (run id, key)
    std::vector<int> cursorSeries_, overlayFirst_;           // per chart
    double cursor_ = std::numeric_limits<double>::quiet_NaN();
    bool overlay_ = false;
    QStringList overlayLook_;  // names and colours the overlay series were styled with
    QString stateName_;
    ControlParams law_;
    QColor bandColour_;    // the band's edges were last styled in
    double detail_ = 1.0;  // setFigureDetail's k
    bool figure_ = false;
    std::vector<bool> wanted_ = std::vector<bool>(ChartCount, true);
    std::vector<int> priority_{Positions, Errors, Sliding, Torques, Phase, State};
    std::vector<ChartPlace> placed_;
    bool fitRows_ = false;
};

}  // namespace sa::ui
