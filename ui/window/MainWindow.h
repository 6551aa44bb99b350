#pragma once
/// @file MainWindow.h
/// The window: control panel, arm view, charts, fuzzy view, toolbar, status bar.
/// It owns the simulation thread and the run's history; panels are widgets of their own.

#include <QElapsedTimer>
#include <QMainWindow>
#include <QTimer>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "control/ControllerRegistry.h"
#include "export/FigureScene.h"
#include "runs/RunList.h"
#include "window/PaceMeter.h"
#include "worker/SampleBatch.h"
#include "worker/SimulationThread.h"

class QDockWidget;
class QLabel;

namespace sa::ui {

class ArmView;
class ChartPanel;
class ControlPanel;
class FuzzyView;
class LessonPanel;
class Presentation;
class RobustnessMap;
class RunsPanel;
class Timeline;
class TunePanel;
class WindowMenus;

class MainWindow : public QMainWindow, public FigureScene {
    Q_OBJECT
  public:
    /// Shortest interval between two repaints of the charts and views: they follow
    /// a timer, started by the first change after a frame, not the samples.
    static constexpr int kFrameMs = 16;
    /// Default width of the scrolling time window, s.
    static constexpr double kDefaultWindowSeconds = 10.0;
    /// The time window's range, s. The charts draw from the run's history, which
    /// keeps at least 60 s after its cap.
    static constexpr double kMinWindowSeconds = 0.5, kMaxWindowSeconds = 60.0;
    /// The settings dock's least width, px (wider in presentation mode if its rows need).
    static constexpr int kSettingsWidth = 340;

    /// useSavedSettings: start from the last scenario and layout (QSettings) and save
    /// them on close; false leaves the saved settings untouched (scripted runs, --fresh).
    explicit MainWindow(bool useSavedSettings = true, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Loads a scenario file or ":preset", resets the run; false and *error on failure.
    bool loadScenario(const QString& spec, QString* error);
    /// Takes s as the new settings and resets the run.
    void useScenario(const Scenario& s);

    void setRunning(bool on);
    void step();
    void reset();
    /// Sim time per wall time; SimulationWorker::kAsFastAsPossible for no pacing.
    void setSpeed(double factor);
    /// The worker pauses by itself once sim time reaches t (scripted runs); < 0 for never.
    void setStopTime(double t);
    /// The charts' scrolling time window, s (clamped to its range).
    void setTimeWindow(double seconds);
    /// Brings the charts and views up to date now (also done by the frame timer);
    /// false when nothing had changed since the last frame.
    bool refreshFrame() override;
    /// The Runs dock under everything for a window at least kCompactHeight high, else a
    /// tab beside the settings (done for the screen on opening; --size asks again).
    void placeRunsDock(int height);
    /// Brings a window that leaves its screen's available area (after a larger text size,
    /// the timeline's values shown) back inside it, shrunk to the area if need be; full
    /// screen and maximized stay.
    void keepOnScreen();
    /// Off: the window stops refreshing by itself and whoever turned it off calls
    /// refreshFrame() (a profile that times each frame).
    void setAutoRefresh(bool on);

    [[nodiscard]] SimulationWorker& worker() const { return *sim_->worker(); }
    /// The selected run's history (an empty one when there is no run).
    [[nodiscard]] const RunHistory& history() const;
    /// Every run as the window knows it, and which one the settings panel edits.
    [[nodiscard]] const RunList& runs() const override { return runs_; }
    [[nodiscard]] RunsPanel& runsPanel() const { return *runsPanel_; }
    /// The scenario last loaded: run names say what differs from it.
    [[nodiscard]] const Scenario& base() const { return base_; }

    // The runs (MainRuns.cpp). A change reaches the worker at once and the window with
    // its next batch.
    /// Adds a run of the law on the selected run's settings; it catches up from t = 0.
    void addRun(ControllerKind kind);
    /// Adds s as a run beside the others (a point of the Robustness map), named name.
    void addScenarioRun(const Scenario& s, const QString& name);
    /// Opens the Robustness map (a floating dock): a sweep of the selected run's
    /// scenario, or a sweep folder, as heat maps; a clicked cell becomes a run.
    void showRobustnessMap();
    [[nodiscard]] RobustnessMap* robustnessMap() const { return robustness_; }
    /// Opens the tuner (a floating dock, MainTune.cpp) on the selected run: its gains tuned
    /// in the background, Apply adds them as a new run beside it.
    void showTuner();
    [[nodiscard]] TunePanel* tuner() const { return tuner_; }
    /// Opens the Study panel (a floating dock, MainStudy.cpp): a finished study's verdict,
    /// ranking and front; "Add as run" adds a law's tuned scenario beside the runs.
    void showStudy();
    /// Replaces the runs by one per law, on the selected run's settings (Table I live); asks
    /// first (Replace / Add beside / Cancel, a dialog named "replaceRuns", its Add beside
    /// button "addBeside") when runs would be lost.
    void addAllControllers();
    /// Replaces the runs by one per law given, on the selected run's settings, at t = 0.
    void compare(const std::vector<ControllerKind>& kinds);
    void removeRun(int id);
    /// The settings panel edits this run from now on.
    void selectRun(int id);
    void setRunVisible(int id, bool shown);
    void soloRun(int id);
    /// Puts the timeline's cursor at t and pauses: every chart shows it, every shown arm
    /// takes its pose then, and the timeline lists the values there.
    void setCursorTime(double t);
    /// Back to the latest time (Run does it too).
    void clearCursor();
    /// The cursor's time, s; NaN while live.
    [[nodiscard]] double cursorTime() const { return cursor_; }
    /// Each shown run's sample at the cursor, as the last frame drew it (run id, sample).
    [[nodiscard]] const std::vector<std::pair<int, Sample>>& atCursor() const { return atCursor_; }
    /// A new run from the selected run's exact state at the cursor, with `changed` (or the
    /// selected run's settings); it waits there until Run. False with a message when there
    /// is no cursor or no room.
    bool branchHere(const Scenario* changed = nullptr);
    /// Sets the window up for lessons()[index] (MainLessons.cpp): its runs from t = 0,
    /// its time window, 1× speed, running, and the Lesson dock beside the charts.
    void openLesson(int index);
    /// The open lesson's panel; nullptr before the first.
    [[nodiscard]] LessonPanel* lessonPanel() const { return lessonPanel_; }
    [[nodiscard]] Timeline& timeline() const { return *timeline_; }
    [[nodiscard]] ChartPanel& charts() const override { return *charts_; }
    [[nodiscard]] ControlPanel& controls() const { return *controls_; }
    [[nodiscard]] ArmView& arm() const { return *arm_; }
    /// The View menu's state: presentation mode and text size.
    [[nodiscard]] Presentation& presentation() const;
    /// The settings the loop reported with its latest batch.
    [[nodiscard]] const Scenario& applied() const { return applied_; }
    [[nodiscard]] double simTime() const override { return simTime_; }
    // The rest of what figures and clips take of the window (FigureScene).
    [[nodiscard]] QWidget& sceneWidget() override { return *this; }
    [[nodiscard]] QWidget* sceneView() const override { return centralWidget(); }
    [[nodiscard]] QStatusBar* sceneStatus() const override { return statusBar(); }
    void onBatchTaken(QObject* receiver, std::function<void(double)> take) override;
    /// Finished at loop.duration, diverged, or neither, as of the latest batch.
    [[nodiscard]] RunStatus runStatus() const { return status_; }
    [[nodiscard]] quint64 appliedGeneration() const { return appliedGen_; }
    /// The worker's generation of the last settings posted, by the panel or a load.
    [[nodiscard]] quint64 lastPosted() const;

  signals:
    /// After each batch from the worker has been taken in.
    void batchTaken(double simTime, quint64 generation);

  protected:
    void closeEvent(QCloseEvent* e) override;
    void resizeEvent(QResizeEvent* e) override;
    /// After a layout request: the size before the timeline's readout, once it has gone.
    bool event(QEvent* e) override;

  private:
    void buildPanels();
    void fitScreen();
    void take(const SampleBatch& b);
    void takeRuns(const SampleBatch& b);
    /// A lesson's part of a batch: its run selected once in, its pause let go once reached.
    void takeLesson(const SampleBatch& b);
    void connectRuns();
    QWidget* chartColumn();
    void showCursorValues();
    void showRuns();
    void showChangeMarks(double t0, double t1);
    [[nodiscard]] std::string nameOf(const Scenario& s) const;
    /// The arm's and the fuzzy model's views after a change of settings.
    void showModel(const Scenario& s);
    void updateStatus();
    void markDirty();
    void restore();
    void persist();

    std::unique_ptr<SimulationThread> sim_;
    RunList runs_;
    RobustnessMap* robustness_ = nullptr;  ///< made on first use, in its own dock
    TunePanel* tuner_ = nullptr;           ///< made on first use, in its own dock
    LessonPanel* lessonPanel_ = nullptr;   ///< made with the first lesson, in lessonDock_
    QDockWidget* lessonDock_ = nullptr;
    Scenario base_;
    /// The lesson's run to select once its runs are in: those of a batch that lists as
    /// many runs as it has, each with an id above every id the set had before.
    struct LessonSelect {
        int idsAbove = 0;
        std::size_t runs = 0, select = 0;
    };
    std::optional<LessonSelect> lessonSelect_;
    double lessonPause_ = -1.0;  ///< the lesson's pause, s, until reached; < 0: none
    QString lessonPausedSaid_;   ///< the status line that said so, cleared when it runs on
    int selectAbove_ = -1;       ///< a branch's: select the first run with a greater id; < 0: none
    int editing_ = 0;            // the run whose settings the panel shows
    double cursor_ = std::numeric_limits<double>::quiet_NaN();
    QSize beforeCursor_;          // the window's size when the cursor left Live
    bool grewForCursor_ = false;  // the readout's lines made it grow since
    bool shrinkPending_ = false;  // Live again: back to beforeCursor_ once the least size falls
    QSize leastWithLines_;        // the least size with the lines, when Live was asked
    std::vector<std::pair<int, Sample>> atCursor_;
    // The Runs table's figures and the status bar change at ≤ 5 Hz while running: readable.
    static constexpr int kReadoutMs = 200;
    QElapsedTimer tableClock_, statusClock_;
    Scenario applied_;
    double simTime_ = 0.0;
    Sample current_;
    RunStatus status_ = RunStatus::Running;
    quint64 appliedGen_ = 0, posted_ = 0;
    std::array<JointMetrics, 2> metrics_{};
    bool useSaved_ = true;
    bool dirty_ = false;
    bool autoRefresh_ = true;
    double windowSeconds_ = kDefaultWindowSeconds;
    double speed_ = 1.0;

    // The measured real-time factor: (wall, sim) pairs over the last second.
    QElapsedTimer wall_;
    PaceMeter pace_;

    ControlPanel* controls_ = nullptr;
    ArmView* arm_ = nullptr;
    ChartPanel* charts_ = nullptr;
    FuzzyView* fuzzy_ = nullptr;
    RunsPanel* runsPanel_ = nullptr;
    Timeline* timeline_ = nullptr;
    WindowMenus* actions_ = nullptr;
    QTimer frameTimer_;
    QLabel* timeLabel_ = nullptr;
    QLabel* rtfLabel_ = nullptr;
    QLabel* rmsLabel_ = nullptr;
    QLabel* alertLabel_ = nullptr;
};

}  // namespace sa::ui
