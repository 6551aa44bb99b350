#include "worker/SimulationWorker.h"

#include <algorithm>
#include <stdexcept>

#include "params/Param.h"

namespace sa::ui {

namespace {
// The worker wakes this often while running or catching up: the loop then steps every
// control period that wall time × speed says is due. Paused, it sleeps until a command
// wakes it.
constexpr int kRunningTickMs = 1;
// "As fast as possible" steps for this long, then returns to the event loop so
// quit(), the commands and publishing stay responsive. Catching up while paused does
// the same.
constexpr auto kFastSlice = std::chrono::milliseconds(8);
// A paced tick never steps for longer than this; the stall rule does the rest.
constexpr auto kPacedBudget = std::chrono::milliseconds(20);
// Steps taken between two looks at the clock (and, catching up, at the queue).
constexpr long kStepsPerClockRead = 64;

double seconds(SampleBatch::Clock::time_point t) {
    return std::chrono::duration<double>(t.time_since_epoch()).count();
}
}  // namespace

// The Simulations record nothing themselves (cap 0): the window keeps every run in its
// own history, so the samples are not held twice.
SimulationWorker::SimulationWorker(const Scenario& s, const std::string& name) : runs_(0) {
    qRegisterMetaType<sa::ui::SampleBatch>();
    batches_.restartAll(runs_);  // (empty yet) the first batch says the set starts
    batches_.restart(runs_.add(s, name));
}

SimulationWorker::~SimulationWorker() = default;

quint64 SimulationWorker::submit(int run, const Scenario& s) {
    const WorkerCommands::Posted p = commands_.post(run, s);
    if (p.wake) wake();
    return p.generation;
}

quint64 SimulationWorker::submit(const Scenario& s) {
    const WorkerCommands::Posted p = commands_.post(std::nullopt, s);
    if (p.wake) wake();
    return p.generation;
}

void SimulationWorker::addRun(const Scenario& s, const std::string& name) {
    push(command::AddRun{s, name});
}

void SimulationWorker::removeRun(int id) {
    push(command::RemoveRun{id});
}

void SimulationWorker::branchRun(int id, long step, const Scenario& changed,
                                 const std::string& name) {
    push(command::BranchRun{id, step, changed, name});
}

void SimulationWorker::replaceRuns(const std::vector<std::pair<Scenario, std::string>>& runs) {
    push(command::ReplaceRuns{runs});
}

void SimulationWorker::setRunning(bool on) {
    push(command::SetRunning{on});
}

void SimulationWorker::setSpeed(double factor) {
    push(command::SetSpeed{factor});
}

void SimulationWorker::requestStep() {
    push(command::Step{});
}

void SimulationWorker::requestReset() {
    push(command::Reset{});
}

void SimulationWorker::setStopTime(double t) {
    push(command::SetStopTime{t});
}

void SimulationWorker::push(WorkerCommand c) {
    if (commands_.push(std::move(c))) wake();
}

// At most one queued tick waits, however many commands arrive (a burst of setting
// changes queues one, not one each); tick() says it came before it takes them.
void SimulationWorker::wake() {
    QMetaObject::invokeMethod(this, "tick", Qt::QueuedConnection);
}

void SimulationWorker::start() {
    timer_ = new QTimer(this);
    timer_->setTimerType(Qt::PreciseTimer);
    timer_->setInterval(kRunningTickMs);
    connect(timer_, &QTimer::timeout, this, &SimulationWorker::tick);
    publish(true);  // the window learns t = 0 and the settings at once
    tick();         // and whatever was asked before the thread ran
}

bool SimulationWorker::drain() {
    bool changed = false;
    for (const WorkerCommand& c : commands_.take())
        changed = std::visit([this](const auto& command) { return run(command); }, c) || changed;
    return changed;
}

bool SimulationWorker::run(const command::SetRunning& c) {
    if (c.on && !running_) pacer_.restart();  // the pace starts again from here
    running_ = c.on;
    return false;
}

bool SimulationWorker::run(const command::Step&) {
    if (!running_) stepOnce();
    return false;
}

bool SimulationWorker::run(const command::Reset&) {
    runs_.reset();
    reported_.clear();
    batches_.restartAll(runs_);
    pacer_.restart();
    return true;
}

bool SimulationWorker::run(const command::SetSpeed& c) {
    speed_ = c.factor;
    return false;
}

bool SimulationWorker::run(const command::SetStopTime& c) {
    stopAt_ = c.t;
    return false;
}

bool SimulationWorker::run(const command::ApplySettings& c) {
    for (const auto& [id, s] : c.runs) {
        Run* r = id ? runs_.find(*id)
                    : (runs_.size() > 0 ? runs_.find(runs_.runs().front().id) : nullptr);
        if (!r) continue;  // removed meanwhile
        try {
            r->sim->setScenario(s);
        } catch (const ValidationError& e) {
            emit settingsRefused(QString::fromUtf8(e.what()));
        }
    }
    generation_ = c.generation;
    appliedAt_ = Clock::now();  // paused, this is when they took effect
    stampStep_ = true;          // running, the end of the first step under them
    return false;
}

// A change to the set: refused whole when it throws; the runs it made start their
// histories in the window, and a late run's catch-up clock starts here.
template <class Change>
bool SimulationWorker::changeSet(Change change) {
    std::vector<int> before;
    for (const Run& r : runs_.runs()) before.push_back(r.id);
    try {
        change();
    } catch (const std::exception& e) {  // ValidationError, a full set
        emit settingsRefused(QString::fromUtf8(e.what()));
    }
    for (const Run& r : runs_.runs())
        if (std::find(before.begin(), before.end(), r.id) == before.end())
            batches_.restart(r.id);  // a new run: the window starts its history
    batches_.setChanged();
    batches_.forgetRemoved(runs_);
    reportCaughtUp();
    return true;
}

bool SimulationWorker::run(const command::AddRun& c) {
    return changeSet([&] { runs_.add(c.scenario, c.name); });
}

bool SimulationWorker::run(const command::RemoveRun& c) {
    return changeSet([&] { runs_.remove(c.id); });
}

bool SimulationWorker::run(const command::BranchRun& c) {
    return changeSet([&] {
        const int b = runs_.branch(c.id, c.step, c.changed, c.name);
        runs_.hold(b, !running_);
    });
}

bool SimulationWorker::run(const command::ReplaceRuns& c) {
    return changeSet([&] {
        for (const auto& [s, name] : c.runs) validate(s);  // all or nothing
        runs_.clear();
        for (const auto& [s, name] : c.runs) runs_.add(s, name);
    });
}

void SimulationWorker::stop() {
    running_ = false;
    commands_.stopped();
}

// Each run that diverged since the last look says so once.
void SimulationWorker::checkDivergence() {
    for (const Run& r : runs_.runs()) {
        const RunStatus now = r.sim->status();
        RunStatus& was = reported_[r.id];
        if (now == RunStatus::Diverged && was != RunStatus::Diverged) {
            if (!runs_.running()) stop();
            const std::string who = runs_.size() > 1 ? r.name + ": " : std::string();
            emit diverged(QString::fromStdString(who + r.sim->divergenceMessage()));
        }
        was = now;
    }
}

void SimulationWorker::reportCaughtUp() {
    for (const CatchUpWatch::CaughtUp& c : catchUps_.look(runs_))
        emit caughtUp(c.id, c.wallMs, c.cpuMs);
}

void SimulationWorker::stepOnce() {
    // As the headless run: no step past loop.duration, and none after a divergence.
    if (!runs_.running()) {
        stop();
        return;
    }
    runs_.step([this](int id, const Sample& s) { batches_.collect(id, s); });
    if (stampStep_) {
        // The torque of this step is the first the new settings shaped.
        appliedAt_ = Clock::now();
        stampStep_ = false;
    }
    if (!runs_.running() || reachedStop(runs_.time(), stopAt_, runs_.dt())) stop();
    checkDivergence();
}

void SimulationWorker::catchUp(Clock::time_point until) {
    // At least one chunk, so that a stream of commands cannot starve it; a command waiting
    // goes before the rest, which would otherwise hold it back by a whole slice.
    do {
        runs_.catchUp(kStepsPerClockRead * 4,
                      [this](int id, const Sample& s) { batches_.collect(id, s); });
    } while (runs_.catchingUp() && Clock::now() < until && !commands_.pending());
    checkDivergence();
    reportCaughtUp();
}

void SimulationWorker::publish(bool force) {
    const auto now = Clock::now();
    if (!force && (!batches_.hasNews() || !batches_.due(now))) return;
    emit batchReady(batches_.make(runs_, generation_, appliedAt_, now));
    publishedGen_ = generation_;
}

void SimulationWorker::tick() {
    commands_.woken();
    if (!timer_) return;  // not started: start() ticks once it is
    bool changed = drain();
    // A finished or diverged set does not go on; the batch tells the window so.
    if (running_ && !runs_.running()) {
        stop();
        changed = true;
    }
    if (running_)
        tickRunning(changed);
    else
        tickPaused(changed);
}

void SimulationWorker::tickPaused(bool changed) {
    // A run added while paused comes up to the others' time all the same.
    if (runs_.catchingUp()) catchUp(Clock::now() + kFastSlice);
    if (runs_.catchingUp()) {
        if (!timer_->isActive()) timer_->start();
    } else {
        timer_->stop();
    }
    // Paused, a batch goes out for what changed only; catching up, at ≤ 60 Hz.
    if (runs_.catchingUp())
        publish(false);
    else if (changed || batches_.hasNews() || generation_ != publishedGen_)
        publish(true);
}

void SimulationWorker::tickRunning(bool changed) {
    if (!timer_->isActive()) timer_->start();
    runs_.releaseHolds();  // a branch waited for its settings while paused: it goes on now

    const auto start = Clock::now();
    const auto budget = speed_ == kAsFastAsPossible ? kFastSlice : kPacedBudget;
    const long due = pacer_.due(seconds(start), runs_.time(), runs_.dt(), speed_);
    for (long done = 0; done < due && running_;) {
        const long chunk = std::min(due - done, kStepsPerClockRead);
        for (long i = 0; i < chunk && running_; ++i) {
            // The step boundary: what the window asked meanwhile comes first, in order
            // (settings act from this step; a longer loop.duration lets a finished run go on).
            if (commands_.pending()) changed = drain() || changed;
            if (running_) stepOnce();
        }
        done += chunk;
        if (Clock::now() - start >= budget) break;
    }
    // The late runs take the rest of the slice (the lockstep itself costs microseconds a
    // period, and steps what fell due meanwhile at the next tick), unless the window asks
    // something first; the event loop then comes round within kFastSlice.
    if (runs_.catchingUp())
        catchUp(std::max(start + Clock::duration(kFastSlice),
                         Clock::now() + Clock::duration(std::chrono::milliseconds(2))));
    publish(changed || !running_);
}

}  // namespace sa::ui
