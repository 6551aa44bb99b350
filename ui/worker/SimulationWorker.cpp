#include "worker/SimulationWorker.h"

#include <algorithm>
#include <stdexcept>

#include "params/Param.h"

namespace sa::ui {

namespace {
// The worker wakes this often while running or catching up: the loop then steps every
// control period that wall time × speed says is due. Paused, it sleeps until a request
// (settings, Step, Reset, Run) wakes it.
constexpr int kRunningTickMs = 1;
// "As fast as possible" steps for this long, then returns to the event loop so
// quit(), the mailbox and publishing stay responsive. Catching up while paused does
// the same.
constexpr auto kFastSlice = std::chrono::milliseconds(8);
// A paced tick never steps for longer than this; the stall rule does the rest.
constexpr auto kPacedBudget = std::chrono::milliseconds(20);
// Steps taken between two looks at the clock (and, catching up, at the mailbox).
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
    const quint64 gen = mailbox_.post(run, s);
    wake();
    return gen;
}

quint64 SimulationWorker::submit(const Scenario& s) {
    return submit(0, s);
}

void SimulationWorker::change(SetChange c) {
    mailbox_.queue(std::move(c));
    wake();
}

void SimulationWorker::addRun(const Scenario& s, const std::string& name) {
    change([s, name](RunSet& set) { set.add(s, name); });
}

void SimulationWorker::removeRun(int id) {
    change([id](RunSet& set) { set.remove(id); });
}

void SimulationWorker::branchRun(int id, long step, const Scenario& changed,
                                 const std::string& name) {
    change([this, id, step, changed, name](RunSet& set) {
        const int b = set.branch(id, step, changed, name);
        set.hold(b, !running_.load());
    });
}

void SimulationWorker::replaceRuns(const std::vector<std::pair<Scenario, std::string>>& runs) {
    change([runs](RunSet& set) {
        for (const auto& [s, name] : runs) validate(s);  // all or nothing
        set.clear();
        for (const auto& [s, name] : runs) set.add(s, name);
    });
}

void SimulationWorker::setRunning(bool on) {
    running_.store(on);
    wake();
}

void SimulationWorker::setSpeed(double factor) {
    speed_.store(factor);
}

void SimulationWorker::requestStep() {
    stepsRequested_.fetch_add(1);
    wake();
}

void SimulationWorker::requestReset() {
    resetRequested_.store(true);
    wake();
}

// At most one queued tick waits, however many requests arrive (a burst of setting
// changes queues one, not one each); tick() clears the flag before it reads them.
void SimulationWorker::wake() {
    if (wakePosted_.exchange(true)) return;
    QMetaObject::invokeMethod(
        this, [this] { tick(); }, Qt::QueuedConnection);
}

void SimulationWorker::start() {
    timer_ = new QTimer(this);
    timer_->setTimerType(Qt::PreciseTimer);
    timer_->setInterval(kRunningTickMs);
    connect(timer_, &QTimer::timeout, this, &SimulationWorker::tick);
    publish(true);  // the window learns t = 0 and the settings at once
    tick();         // and whatever was asked before the thread ran
}

void SimulationWorker::applyMailbox() {
    SettingsMailbox::Contents in = mailbox_.take();
    for (SetChange& c : in.changes) {
        std::vector<int> before;
        for (const Run& r : runs_.runs()) before.push_back(r.id);
        try {
            c(runs_);
        } catch (const std::exception& e) {  // ValidationError, a full set
            emit settingsRefused(QString::fromUtf8(e.what()));
        }
        for (const Run& r : runs_.runs())
            if (std::find(before.begin(), before.end(), r.id) == before.end())
                batches_.restart(r.id);  // a new run: the window starts its history
        setChanged_ = true;
        batches_.setChanged();
    }
    batches_.forgetRemoved(runs_);
    for (const auto& [id, s] : in.settings) {
        Run* r = id == 0 ? (runs_.size() > 0 ? runs_.find(runs_.runs().front().id) : nullptr)
                         : runs_.find(id);
        if (!r) continue;  // removed meanwhile
        try {
            r->sim->setScenario(s);
        } catch (const ValidationError& e) {
            emit settingsRefused(QString::fromUtf8(e.what()));
        }
    }
    if (!in.settings.empty()) {
        generation_ = in.generation;
        appliedAt_ = Clock::now();  // paused, this is when they took effect
        stampStep_ = true;          // running, the end of the first step under them
    }
    if (!in.changes.empty()) reportCaughtUp();  // a late run's clock starts here
}

bool SimulationWorker::canStep() {
    // Settings posted since the last step act from the next one; a longer
    // loop.duration among them lets a finished run go on.
    if (mailbox_.full()) applyMailbox();
    return runs_.running();
}

// Each run that diverged since the last look says so once.
void SimulationWorker::checkDivergence() {
    for (const Run& r : runs_.runs()) {
        const RunStatus now = r.sim->status();
        RunStatus& was = reported_[r.id];
        if (now == RunStatus::Diverged && was != RunStatus::Diverged) {
            if (!runs_.running()) running_.store(false);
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
    if (!canStep()) {
        running_.store(false);
        return;
    }
    runs_.step([this](int id, const Sample& s) { batches_.collect(id, s); });
    if (stampStep_) {
        // The torque of this step is the first the new settings shaped.
        appliedAt_ = Clock::now();
        stampStep_ = false;
    }
    const double stop = stopAt_.load();
    if (!runs_.running() || reachedStop(runs_.time(), stop, runs_.dt())) running_.store(false);
    checkDivergence();
}

// What the window asks (settings, a change to the set, a step, a reset, pause or run)
// goes before catching up, which would otherwise hold it back by a whole slice.
bool SimulationWorker::asked() const {
    return mailbox_.full() || resetRequested_.load() || stepsRequested_.load() > 0 ||
           wakePosted_.load();
}

void SimulationWorker::catchUp(Clock::time_point until) {
    // At least one chunk, so that a stream of requests cannot starve it.
    do {
        runs_.catchUp(kStepsPerClockRead * 4,
                      [this](int id, const Sample& s) { batches_.collect(id, s); });
    } while (runs_.catchingUp() && Clock::now() < until && !asked());
    checkDivergence();
    reportCaughtUp();
}

void SimulationWorker::publish(bool force) {
    const auto now = Clock::now();
    if (!force && (!batches_.hasNews() || !batches_.due(now))) return;
    emit batchReady(batches_.make(runs_, generation_, appliedAt_, now));
    publishedGen_ = generation_;
    setChanged_ = false;
}

void SimulationWorker::tick() {
    wakePosted_.store(false);
    if (!timer_) return;  // not started: start() ticks once it is
    bool changed = resetIfAsked();
    if (mailbox_.full()) {
        applyMailbox();
        changed = changed || setChanged_;
    }
    if (running_.load()) {
        // A reset asked just before Run may have come after the look above. Looked at
        // again now that Run has been seen, it cannot be missed: the window asks for the
        // reset first, so it is there before Run is. (Step likewise, in tickPaused.)
        changed = resetIfAsked() || changed;
        // A finished or diverged set does not go on; the batch tells the window so.
        if (!canStep()) {
            running_.store(false);
            changed = true;
        }
    }
    if (running_.load())
        tickRunning(changed);
    else
        tickPaused(changed);
}

bool SimulationWorker::resetIfAsked() {
    if (!resetRequested_.exchange(false)) return false;
    if (mailbox_.full()) applyMailbox();  // a reset applies the latest settings
    runs_.reset();
    reported_.clear();
    batches_.restartAll(runs_);
    pacer_.restart();
    return true;
}

void SimulationWorker::tickPaused(bool changed) {
    wasRunning_ = false;
    const int steps = stepsRequested_.exchange(0);
    if (steps > 0) changed = resetIfAsked() || changed;  // Reset, then Step: in that order
    for (int n = steps; n > 0; --n) stepOnce();
    // A run added while paused comes up to the others' time all the same.
    if (runs_.catchingUp()) catchUp(Clock::now() + kFastSlice);
    if (runs_.catchingUp()) {
        if (!timer_->isActive()) timer_->start();
    } else {
        timer_->stop();
    }
    if (mailbox_.full()) applyMailbox();  // so a paused window sees its settings applied
    // Paused, a batch goes out for what changed only; catching up, at ≤ 60 Hz.
    if (runs_.catchingUp())
        publish(false);
    else if (changed || batches_.hasNews() || generation_ != publishedGen_)
        publish(true);
}

void SimulationWorker::tickRunning(bool changed) {
    if (!timer_->isActive()) timer_->start();
    runs_.releaseHolds();  // a branch waited for its settings while paused: it goes on now
    stepsRequested_.store(0);
    if (!wasRunning_) pacer_.restart();
    wasRunning_ = true;

    const double speed = speed_.load();
    const auto start = Clock::now();
    const auto budget = speed == kAsFastAsPossible ? kFastSlice : kPacedBudget;
    const long due = pacer_.due(seconds(start), runs_.time(), runs_.dt(), speed);
    for (long done = 0; done < due && running_.load();) {
        const long chunk = std::min(due - done, kStepsPerClockRead);
        for (long i = 0; i < chunk && running_.load(); ++i) stepOnce();
        done += chunk;
        if (Clock::now() - start >= budget) break;
    }
    // The late runs take the rest of the slice (the lockstep itself costs microseconds a
    // period, and steps what fell due meanwhile at the next tick), unless the window asks
    // something first; the event loop then comes round within kFastSlice.
    if (runs_.catchingUp())
        catchUp(std::max(start + Clock::duration(kFastSlice),
                         Clock::now() + Clock::duration(std::chrono::milliseconds(2))));
    publish(changed || !running_.load());
}

}  // namespace sa::ui
