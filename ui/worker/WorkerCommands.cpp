#include "worker/WorkerCommands.h"

#include <algorithm>
#include <utility>

namespace sa::ui {

bool WorkerCommands::push(WorkerCommand c) {
    std::lock_guard lock(mutex_);
    if (const auto* r = std::get_if<command::SetRunning>(&c)) running_ = r->on;
    queue_.push_back(std::move(c));
    return !std::exchange(wakeOnItsWay_, true);
}

WorkerCommands::Posted WorkerCommands::post(std::optional<int> run, const Scenario& s) {
    std::lock_guard lock(mutex_);
    const Posted out{++generation_, !std::exchange(wakeOnItsWay_, true)};
    auto* last = queue_.empty() ? nullptr : std::get_if<command::ApplySettings>(&queue_.back());
    if (!last)
        last = &std::get<command::ApplySettings>(queue_.emplace_back(command::ApplySettings{}));
    // The run's earlier settings give way; the latest goes last, so that it also wins over
    // settings addressed to the same run the other way (by id, or as the first run).
    if (!last->runs.empty() && last->runs.back().run == run) {
        last->runs.back().settings = s;  // the same run again: in place, nothing allocated
    } else {
        std::erase_if(last->runs,
                      [&](const command::ApplySettings::ForRun& f) { return f.run == run; });
        last->runs.push_back({run, s});
    }
    last->generation = out.generation;
    return out;
}

void WorkerCommands::woken() {
    std::lock_guard lock(mutex_);
    wakeOnItsWay_ = false;
}

std::vector<WorkerCommand> WorkerCommands::take() {
    std::lock_guard lock(mutex_);
    std::vector<WorkerCommand> out;
    out.swap(queue_);
    return out;
}

bool WorkerCommands::pending() const {
    std::lock_guard lock(mutex_);
    return !queue_.empty();
}

bool WorkerCommands::running() const {
    std::lock_guard lock(mutex_);
    return running_;
}

void WorkerCommands::stopped() {
    std::lock_guard lock(mutex_);
    const bool asked = std::any_of(queue_.begin(), queue_.end(), [](const WorkerCommand& c) {
        return std::holds_alternative<command::SetRunning>(c);
    });
    if (!asked) running_ = false;
}

}  // namespace sa::ui
