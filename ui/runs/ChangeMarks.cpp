#include "runs/ChangeMarks.h"

#include "sim/LiveSettings.h"
#include "sim/ScenarioDifference.h"

namespace sa::ui {

void ChangeMarks::restart(const Scenario& applied) {
    live_ = applied;
    marks_.clear();
}

void ChangeMarks::take(double t, const Scenario& applied) {
    const Scenario next = liveSettings(live_, applied);
    if (next == live_) return;
    const bool join = !marks_.empty() && t - marks_.back().last < kJoinSeconds;
    const Scenario& from = join ? marks_.back().before : live_;
    const std::string what = describeChange(from, next, Wording::Symbols);  // for people
    if (join) {
        if (what.empty())
            marks_.pop_back();  // back where the joined change started
        else {
            marks_.back().what = QString::fromStdString(what);
            marks_.back().last = t;
        }
    } else if (!what.empty()) {
        marks_.push_back({t, QString::fromStdString(what), live_, t});
        if (marks_.size() > kMaxMarks) marks_.erase(marks_.begin());
    }
    live_ = next;
}

}  // namespace sa::ui
