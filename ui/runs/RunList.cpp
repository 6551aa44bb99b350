#include "runs/RunList.h"

#include <algorithm>

#include "plot/Palette.h"

namespace sa::ui {

const std::array<QColor, 8>& RunList::palette() {
    // Tableau 10 without its grey (the reference's) and olive.
    using namespace colour;
    static const std::array<QColor, 8> colours{QColor(kBlue), QColor(kOrange), QColor(kGreen),
                                               QColor(kRed),  QColor(kPurple), QColor(kBrown),
                                               QColor(kPink), QColor(kCyan)};
    return colours;
}

bool RunList::take(const SampleBatch& b) {
    capped_.clear();
    snapCapped_.clear();
    const std::size_t before = runs_.size();
    // Runs the batch no longer lists are gone, with their history.
    const auto gone = std::remove_if(runs_.begin(), runs_.end(),
                                     [&](const RunView& r) { return b.find(r.id) == nullptr; });
    const bool removed = gone != runs_.end();
    runs_.erase(gone, runs_.end());
    std::vector<RunView> next;
    next.reserve(b.runs.size());
    for (const RunBatch& rb : b.runs) {
        RunView* existing = find(rb.id);
        if (existing) {
            next.push_back(std::move(*existing));
        } else {
            RunView v;
            v.id = rb.id;
            v.history = RunHistory(cap_);
            std::array<bool, 8> used{};
            for (const RunView& r : runs_) used[std::size_t(r.slot)] = true;
            for (const RunView& r : next) used[std::size_t(r.slot)] = true;
            v.slot = int(std::find(used.begin(), used.end(), false) - used.begin()) % 8;
            v.colour = palette()[std::size_t(v.slot)];
            next.push_back(std::move(v));
        }
        RunView& v = next.back();
        if (rb.reset) v.history.clear();
        // Only a batch whose settings differ from the last one's can change them: the
        // field tables are not walked for every batch of every run.
        if (rb.reset || !existing)
            v.changes.restart(rb.applied);
        else if (rb.applied != v.applied)
            v.changes.take(v.time, rb.applied);  // taken after v.time, the batch's start
        const bool wasTruncated = v.history.truncated();
        v.history.append(rb.samples);
        if (v.history.truncated() && !wasTruncated) capped_.push_back(v.id);
        v.name = QString::fromStdString(rb.name);
        v.current = rb.current;
        v.metrics = rb.metrics;
        v.status = rb.status;
        v.lagging = rb.lagging;
        v.held = rb.held;
        if (rb.snapshotsFull && !v.snapshotsFull) snapCapped_.push_back(v.id);
        v.snapshotsFull = rb.snapshotsFull;
        v.branchedAt = rb.branchedAt;
        v.steps = rb.steps;
        v.time = rb.time;
        v.dt = rb.dt;
        v.applied = rb.applied;
    }
    runs_ = std::move(next);
    return removed || runs_.size() != before;
}

const RunView* RunList::find(int id) const {
    for (const RunView& r : runs_)
        if (r.id == id) return &r;
    return nullptr;
}

RunView* RunList::find(int id) {
    return const_cast<RunView*>(std::as_const(*this).find(id));
}

const RunView* RunList::selected() const {
    if (const RunView* r = find(selected_)) return r;
    return runs_.empty() ? nullptr : &runs_.front();
}

int RunList::selectedId() const {
    const RunView* r = selected();
    return r ? r->id : 0;
}

void RunList::setVisible(int id, bool on) {
    if (RunView* r = find(id)) r->visible = on;
}

void RunList::rename(int id, const QString& name) {
    if (RunView* r = find(id)) r->name = name;
}

void RunList::solo(int id) {
    for (RunView& r : runs_) r.visible = r.id == id;
}

std::size_t RunList::samplesHeld() const {
    std::size_t n = 0;
    for (const RunView& r : runs_) n += r.history.samples().size();
    return n;
}

const Sample* sampleAt(const RunHistory& h, double t) {
    const auto& s = h.samples();
    if (s.empty()) return nullptr;
    const auto it =
        std::upper_bound(s.begin(), s.end(), t, [](double x, const Sample& a) { return x < a.t; });
    return it == s.begin() ? &s.front() : &*(it - 1);
}

}  // namespace sa::ui
