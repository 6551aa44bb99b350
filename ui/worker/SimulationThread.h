#pragma once
/// @file SimulationThread.h
/// The simulation worker together with the thread it lives in.

#include <QThread>
#include <string>

#include "worker/SimulationWorker.h"

namespace sa::ui {

/// Owns a SimulationWorker and the QThread it lives in; quit() + wait() on destruction.
/// The thread starts with start(), once the worker's signals are connected: its
/// first batch, the state at t = 0, then reaches them.
class SimulationThread {
  public:
    explicit SimulationThread(const Scenario& s, const std::string& name = {});
    ~SimulationThread();
    SimulationThread(const SimulationThread&) = delete;
    SimulationThread& operator=(const SimulationThread&) = delete;

    void start();
    [[nodiscard]] SimulationWorker* worker() const { return worker_; }

  private:
    QThread thread_;
    SimulationWorker* worker_;
    bool started_ = false;
};

}  // namespace sa::ui
