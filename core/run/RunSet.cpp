#include "run/RunSet.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace sa {

namespace {

// Half a period of slack, so that times computed as steps × dt compare as steps do.
bool behind(const Simulation& sim, double t) {
    return sim.time() < t - 0.5 * sim.dt();
}

}  // namespace

int RunSet::add(const Scenario& s, std::string name) {
    if (full()) throw std::length_error("a comparison holds at most 8 runs");
    return adopt(std::make_unique<Simulation>(s, recordCap_), std::move(name));
}

int RunSet::adopt(std::unique_ptr<Simulation> sim, std::string name) {
    if (full()) throw std::length_error("a comparison holds at most 8 runs");
    if (runs_.empty()) {
        dt_ = sim->dt();
        steps_ = 0;
    }
    Run r;
    r.id = nextId_++;
    r.name = std::move(name);
    r.sim = std::move(sim);
    r.log.offer(*r.sim);  // the state it starts from
    runs_.push_back(std::move(r));
    return runs_.back().id;
}

int RunSet::branch(int id, long step, const Scenario& changed, std::string name) {
    const Run* from = find(id);
    if (!from) throw std::invalid_argument("no run " + std::to_string(id) + " to branch from");
    if (full()) throw std::length_error("a comparison holds at most 8 runs");
    if (step > from->sim->stepCount())
        throw std::out_of_range("step " + std::to_string(step) + ": the run is only at step " +
                                std::to_string(from->sim->stepCount()));
    validate(changed);
    const Snapshot at = seek(from->log, step);
    auto sim = std::make_unique<Simulation>(at.scenario, recordCap_);
    sim->restore(at);
    sim->setScenario(changed);
    const int nid = adopt(std::move(sim), std::move(name));
    find(nid)->branchedAt = step;
    return nid;
}

void RunSet::hold(int id, bool on) {
    if (Run* r = find(id)) r->held = on;
}

bool RunSet::remove(int id) {
    const auto it =
        std::find_if(runs_.begin(), runs_.end(), [id](const Run& r) { return r.id == id; });
    if (it == runs_.end()) return false;
    runs_.erase(it);
    if (runs_.empty()) steps_ = 0;
    return true;
}

void RunSet::clear() {
    runs_.clear();
    steps_ = 0;
}

Run* RunSet::find(int id) {
    for (Run& r : runs_)
        if (r.id == id) return &r;
    return nullptr;
}

const Run* RunSet::find(int id) const {
    return const_cast<RunSet*>(this)->find(id);
}

bool RunSet::lagging(const Run& r) const {
    return r.sim->status() == RunStatus::Running && behind(*r.sim, time());
}

bool RunSet::anyLagging() const {
    return std::any_of(runs_.begin(), runs_.end(), [this](const Run& r) { return lagging(r); });
}

bool RunSet::catchingUp() const {
    return std::any_of(runs_.begin(), runs_.end(),
                       [this](const Run& r) { return !r.held && lagging(r); });
}

void RunSet::releaseHolds() {
    for (Run& r : runs_) r.held = false;
}

bool RunSet::running() const {
    return std::any_of(runs_.begin(), runs_.end(), [this](const Run& r) {
        return r.sim->status() == RunStatus::Running && !lagging(r);
    });
}

long RunSet::stepTo(Run& r, double t, long max, const SampleSink& sink) {
    long n = 0;
    Simulation& sim = *r.sim;
    while (n < max && sim.status() == RunStatus::Running && behind(sim, t)) {
        const Sample& s = sim.step();
        r.log.offer(sim);
        ++n;
        if (sink) sink(r.id, s);
    }
    return n;
}

bool RunSet::step(const SampleSink& sink) {
    if (!running()) return false;
    // Who is in the lockstep is decided before the clock moves: a lagging run stays behind.
    const double before = time();
    ++steps_;
    const double now = time();
    for (Run& r : runs_)
        if (!behind(*r.sim, before)) stepTo(r, now, std::numeric_limits<long>::max(), sink);
    return true;
}

long RunSet::catchUp(long maxSteps, const SampleSink& sink) {
    long done = 0;
    while (done < maxSteps) {
        Run* furthest = nullptr;
        for (Run& r : runs_)
            if (lagging(r) && !r.held && (!furthest || r.sim->time() < furthest->sim->time()))
                furthest = &r;
        if (!furthest) break;
        // In slices, so that several lagging runs come up together.
        const long slice = std::min<long>(maxSteps - done, 256);
        done += stepTo(*furthest, time(), slice, sink);
    }
    return done;
}

void RunSet::reset() {
    for (Run& r : runs_) {
        r.sim->reset();
        r.log.clear();
        r.log.offer(*r.sim);
        r.held = false;
        r.branchedAt = -1;  // from t = 0 now, with the settings it took
    }
    steps_ = 0;
    if (!runs_.empty()) dt_ = runs_.front().sim->dt();
}

}  // namespace sa
