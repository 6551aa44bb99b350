#pragma once
/// @file RunList.h
/// The window's copy of the worker's runs: each run's history, state, metrics, colour
/// and visibility, kept in step with the batches.

#include <QColor>
#include <QString>
#include <array>
#include <vector>

#include "runs/ChangeMarks.h"
#include "runs/RunHistory.h"
#include "worker/SampleBatch.h"

namespace sa::ui {

/// One run as the window knows it.
struct RunView {
    int id = 0;
    QString name;  ///< what differs from the loaded scenario, e.g. "smc"
    QColor colour;
    int slot = 0;  ///< index of the colour in RunList::palette()
    bool visible = true;
    RunHistory history;
    Sample current;
    std::array<JointMetrics, 2> metrics{};
    RunStatus status = RunStatus::Running;
    bool lagging = false;
    bool held = false;           ///< a branch waiting for the set to run
    bool snapshotsFull = false;  ///< its snapshot log reached its cap
    double branchedAt = -1.0;    ///< s; < 0 for a run from t = 0
    long steps = 0;
    double time = 0.0;
    double dt = 1e-3;  ///< the control period the run steps at, s
    Scenario applied;
    /// The moments its settings changed since its last reset.
    ChangeMarks changes;
};

/// The runs, in the worker's order, and which one the settings panel edits.
class RunList {
  public:
    /// One colour per run slot, readable on white and told apart at a distance.
    [[nodiscard]] static const std::array<QColor, 8>& palette();

    explicit RunList(std::size_t historyCap = RunHistory::kDefaultCap) : cap_(historyCap) {}

    /// Takes a batch: adds the runs it lists for the first time (each takes the first free
    /// colour), drops those it no longer lists with their history, appends samples.
    /// Returns true when runs came or went.
    bool take(const SampleBatch& b);
    void clear() { runs_.clear(); }

    [[nodiscard]] const std::vector<RunView>& runs() const { return runs_; }
    [[nodiscard]] std::size_t size() const { return runs_.size(); }
    [[nodiscard]] const RunView* find(int id) const;
    [[nodiscard]] RunView* find(int id);
    /// The run the settings panel edits: the one selected, else the first; nullptr if none.
    [[nodiscard]] const RunView* selected() const;
    [[nodiscard]] int selectedId() const;
    void select(int id) { selected_ = id; }
    void setVisible(int id, bool on);
    void rename(int id, const QString& name);
    /// Shows this run alone.
    void solo(int id);
    /// The runs whose history reached its cap in the last take().
    [[nodiscard]] const std::vector<int>& newlyCapped() const { return capped_; }
    /// The runs whose snapshot log reached its cap in the last take().
    [[nodiscard]] const std::vector<int>& newlySnapshotCapped() const { return snapCapped_; }
    /// Samples held over every run's history.
    [[nodiscard]] std::size_t samplesHeld() const;

  private:
    std::size_t cap_;
    std::vector<RunView> runs_;
    int selected_ = 0;
    std::vector<int> capped_, snapCapped_;
};

/// The sample of h at time t: the last one at or before t (the first when t precedes it);
/// nullptr for an empty history.
[[nodiscard]] const Sample* sampleAt(const RunHistory& h, double t);

}  // namespace sa::ui
