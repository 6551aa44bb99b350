#include "worker/SimulationThread.h"

namespace sa::ui {

SimulationThread::SimulationThread(const Scenario& s, const std::string& name)
    : worker_(new SimulationWorker(s, name)) {
    thread_.setObjectName("simulation");
    worker_->moveToThread(&thread_);
    QObject::connect(&thread_, &QThread::started, worker_, &SimulationWorker::start);
    QObject::connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
}

void SimulationThread::start() {
    started_ = true;
    thread_.start();
}

// A thread that never ran never deletes its worker on finishing.
SimulationThread::~SimulationThread() {
    if (!started_) {
        delete worker_;
        return;
    }
    thread_.quit();
    thread_.wait();
}

}  // namespace sa::ui
