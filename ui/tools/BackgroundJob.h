#pragma once
/// @file BackgroundJob.h
/// A long computation of the window (the robustness map's sweep, the tuner's search) on a
/// thread of Qt's pool: the window stays responsive, the work reports how far it is, and
/// Cancel reaches it through its stop token (run/StopToken.h), which the core's loops
/// read at every step. The work hands its result over in memory, read once finished().

#include <QFuture>
#include <QObject>

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>

#include "run/StopToken.h"

template <typename T>
class QFutureWatcher;

namespace sa::ui {

class BackgroundJob : public QObject {
    Q_OBJECT
  public:
    /// How far the work is (runs, evaluations): callable from the work's thread.
    using Progress = std::function<void(std::size_t done)>;
    /// The work, on the pool's thread: it stops soon after `stop` is requested.
    using Work = std::function<void(const StopToken& stop, const Progress& progress)>;

    explicit BackgroundJob(QObject* parent = nullptr);
    /// Stops the work and waits for it.
    ~BackgroundJob() override;

    /// Starts work; false, doing nothing, while another runs.
    bool start(Work work);
    /// Asks the work to stop; finished() follows once it has.
    void requestStop();
    /// Stops the work and waits for it; no finished() follows: what it made is dropped.
    void stopAndWait();
    /// From start() until finished() (or stopAndWait()).
    [[nodiscard]] bool running() const { return watcher_ != nullptr; }
    /// What the work last reported (0 at its start).
    [[nodiscard]] std::size_t done() const { return done_->load(); }

  signals:
    /// The work reported progress; coalesced, so a fast work does not flood the window.
    void progressed();
    /// The work has returned: its result can be read.
    void finished();

  private:
    void reportProgress();

    std::shared_ptr<StopToken> stop_;
    std::shared_ptr<std::atomic<std::size_t>> done_ = std::make_shared<std::atomic<std::size_t>>(0);
    std::atomic<bool> progressPending_{false};
    QFuture<void> future_;
    QFutureWatcher<void>* watcher_ = nullptr;
};

}  // namespace sa::ui
