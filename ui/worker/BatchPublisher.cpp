#include "worker/BatchPublisher.h"

#include <chrono>

namespace sa::ui {

void BatchPublisher::restartAll(const RunSet& runs) {
    pending_.clear();
    for (const Run& r : runs.runs()) pending_[r.id].reset = true;
    resetAll_ = true;
}

void BatchPublisher::forgetRemoved(const RunSet& runs) {
    for (auto it = pending_.begin(); it != pending_.end();)
        it = runs.find(it->first) ? std::next(it) : pending_.erase(it);
}

bool BatchPublisher::hasNews() const {
    bool any = setChanged_ || resetAll_;
    for (const auto& [id, p] : pending_) any = any || !p.samples.empty() || p.reset;
    return any;
}

bool BatchPublisher::due(Clock::time_point now) const {
    return now - last_ >= std::chrono::duration<double>(kPublishSeconds);
}

SampleBatch BatchPublisher::make(const RunSet& runs, quint64 generation,
                                 Clock::time_point appliedAt, Clock::time_point now) {
    SampleBatch b;
    b.reset = resetAll_;
    b.time = runs.time();
    b.steps = runs.steps();
    b.dt = runs.dt();
    bool anyDiverged = false;
    for (const Run& r : runs.runs()) {
        RunBatch rb = std::move(pending_[r.id]);
        rb.id = r.id;
        rb.name = r.name;
        rb.time = r.sim->time();
        rb.steps = r.sim->stepCount();
        rb.dt = r.sim->dt();
        rb.metrics = r.sim->metrics().joints();
        rb.current = r.sim->lastSample();
        rb.status = r.sim->status();
        rb.lagging = runs.lagging(r);
        rb.held = r.held;
        rb.snapshotsFull = r.log.full();
        rb.branchedAt = r.branchedAt >= 0 ? double(r.branchedAt) * r.sim->dt() : -1.0;
        rb.applied = r.sim->scenario();
        anyDiverged = anyDiverged || rb.status == RunStatus::Diverged;
        b.runs.push_back(std::move(rb));
    }
    b.status = runs.running() || runs.catchingUp()
                   ? RunStatus::Running
                   : (anyDiverged ? RunStatus::Diverged : RunStatus::Finished);
    if (runs.size() == 0) b.status = RunStatus::Finished;
    b.generation = generation;
    b.appliedAt = appliedAt;
    pending_.clear();
    resetAll_ = false;
    setChanged_ = false;
    last_ = now;
    return b;
}

}  // namespace sa::ui
