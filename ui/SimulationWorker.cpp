#include "SimulationWorker.h"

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
// quit(), the mailbox and publishing stay responsive. Catching up does the same.
constexpr auto kFastSlice = std::chrono::milliseconds(8);
// A paced tick never steps for longer than this; the stall rule does the rest.
constexpr auto kPacedBudget = std::chrono::milliseconds(20);
// Steps taken between two looks at the clock.
constexpr long kStepsPerClockRead = 64;

double seconds(SampleBatch::Clock::time_point t) {
    return std::chrono::duration<double>(t.time_since_epoch()).count();
}
}  // namespace

// The Simulations record nothing themselves (cap 0): the window keeps every run in its
// own history, so the samples are not held twice.
SimulationWorker::SimulationWorker(const Scenario& s, const std::string& name) : runs_(0) {
    qRegisterMetaType<sa::ui::SampleBatch>();
    const int id = runs_.add(s, name);
    pending_[id].reset = true;
    pendingReset_ = true;
}

SimulationWorker::~SimulationWorker() = default;

quint64 SimulationWorker::submit(int run, const Scenario& s) {
    std::lock_guard lock(mailboxMutex_);
    mailbox_[run] = s;
    const quint64 gen = posted_.load() + 1;
    posted_.store(gen);
    mailboxFull_.store(true, std::memory_order_release);
    wake();
    return gen;
}

quint64 SimulationWorker::submit(const Scenario& s) {
    return submit(0, s);
}

void SimulationWorker::change(SetChange c) {
    {
        std::lock_guard lock(mailboxMutex_);
        changes_.push_back(std::move(c));
        mailboxFull_.store(true, std::memory_order_release);
    }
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
    lastPublish_ = Clock::now();
    publish(true);  // the window learns t = 0 and the settings at once
    tick();         // and whatever was asked before the thread ran
}

void SimulationWorker::applyMailbox() {
    std::map<int, Scenario> settings;
    std::vector<SetChange> changes;
    quint64 gen = 0;
    {
        std::lock_guard lock(mailboxMutex_);
        settings.swap(mailbox_);
        changes.swap(changes_);
        mailboxFull_.store(false, std::memory_order_relaxed);
        gen = posted_.load();
    }
    for (SetChange& c : changes) {
        std::vector<int> before;
        for (const Run& r : runs_.runs()) before.push_back(r.id);
        try {
            c(runs_);
        } catch (const std::exception& e) {  // ValidationError, a full set
            emit settingsRefused(QString::fromUtf8(e.what()));
        }
        for (const Run& r : runs_.runs())
            if (std::find(before.begin(), before.end(), r.id) == before.end())
                pending_[r.id].reset = true;  // a new run: the window starts its history
        setChanged_ = true;
    }
    for (auto it = pending_.begin(); it != pending_.end();)
        it = runs_.find(it->first) ? std::next(it) : pending_.erase(it);
    for (const auto& [id, s] : settings) {
        Run* r = id == 0 ? (runs_.size() > 0 ? runs_.find(runs_.runs().front().id) : nullptr)
                         : runs_.find(id);
        if (!r) continue;  // removed meanwhile
        try {
            r->sim->setScenario(s);
        } catch (const ValidationError& e) {
            emit settingsRefused(QString::fromUtf8(e.what()));
        }
    }
    if (!settings.empty()) {
        generation_ = gen;
        appliedAt_ = Clock::now();
    }
}

bool SimulationWorker::canStep() {
    // Settings posted since the last step act from the next one; a longer
    // loop.duration among them lets a finished run go on.
    if (mailboxFull_.load(std::memory_order_acquire)) applyMailbox();
    return runs_.running();
}

void SimulationWorker::collect(int id, const Sample& s) {
    pending_[id].samples.push_back(s);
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

void SimulationWorker::stepOnce() {
    // As the headless run: no step past loop.duration, and none after a divergence.
    if (!canStep()) {
        running_.store(false);
        return;
    }
    runs_.step([this](int id, const Sample& s) { collect(id, s); });
    const double stop = stopAt_.load();
    if (!runs_.running() || (stop >= 0.0 && runs_.time() >= stop - 0.5 * runs_.dt()))
        running_.store(false);
    checkDivergence();
}

void SimulationWorker::catchUp(Clock::duration budget) {
    const auto start = Clock::now();
    while (runs_.catchingUp() && Clock::now() - start < budget)
        runs_.catchUp(kStepsPerClockRead * 4, [this](int id, const Sample& s) { collect(id, s); });
    checkDivergence();
}

bool SimulationWorker::hasNews() const {
    bool any = setChanged_ || pendingReset_;
    for (const auto& [id, p] : pending_) any = any || !p.samples.empty() || p.reset;
    return any;
}

void SimulationWorker::publish(bool force) {
    const auto now = Clock::now();
    if (!force &&
        (!hasNews() || now - lastPublish_ < std::chrono::duration<double>(kPublishSeconds)))
        return;
    SampleBatch b;
    b.reset = pendingReset_;
    b.time = runs_.time();
    b.steps = runs_.steps();
    b.dt = runs_.dt();
    bool anyDiverged = false;
    for (const Run& r : runs_.runs()) {
        RunBatch rb = std::move(pending_[r.id]);
        rb.id = r.id;
        rb.name = r.name;
        rb.time = r.sim->time();
        rb.steps = r.sim->stepCount();
        rb.dt = r.sim->dt();
        rb.metrics = r.sim->metrics().joints();
        rb.current = r.sim->lastSample();
        rb.status = r.sim->status();
        rb.lagging = runs_.lagging(r);
        rb.held = r.held;
        rb.snapshotsFull = r.log.full();
        rb.branchedAt = r.branchedAt >= 0 ? double(r.branchedAt) * r.sim->dt() : -1.0;
        rb.applied = r.sim->scenario();
        anyDiverged = anyDiverged || rb.status == RunStatus::Diverged;
        b.runs.push_back(std::move(rb));
    }
    b.status = runs_.running() || runs_.catchingUp()
                   ? RunStatus::Running
                   : (anyDiverged ? RunStatus::Diverged : RunStatus::Finished);
    if (runs_.size() == 0) b.status = RunStatus::Finished;
    b.generation = generation_;
    b.appliedAt = appliedAt_;
    pending_.clear();
    pendingReset_ = false;
    setChanged_ = false;
    emit batchReady(std::move(b));
    publishedGen_ = generation_;
    lastPublish_ = now;
}

void SimulationWorker::tick() {
    wakePosted_.store(false);
    if (!timer_) return;  // not started: start() ticks once it is
    bool changed = false;
    if (resetRequested_.exchange(false)) {
        if (mailboxFull_.load()) applyMailbox();  // a reset applies the latest settings
        runs_.reset();
        pending_.clear();
        reported_.clear();
        for (const Run& r : runs_.runs()) pending_[r.id].reset = true;
        pendingReset_ = true;
        pacer_.restart();
        changed = true;
    }
    if (mailboxFull_.load()) {
        applyMailbox();
        changed = changed || setChanged_;
    }
    // A finished or diverged set does not go on; the batch tells the window so.
    if (running_.load() && !canStep()) {
        running_.store(false);
        changed = true;
    }
    if (!running_.load()) {
        wasRunning_ = false;
        for (int n = stepsRequested_.exchange(0); n > 0; --n) stepOnce();
        // A run added while paused comes up to the others' time all the same.
        if (runs_.catchingUp()) catchUp(kFastSlice);
        if (runs_.catchingUp()) {
            if (!timer_->isActive()) timer_->start();
        } else {
            timer_->stop();
        }
        if (mailboxFull_.load()) applyMailbox();  // so a paused window sees its settings applied
        // Paused, a batch goes out for what changed only; catching up, at ≤ 60 Hz.
        if (runs_.catchingUp())
            publish(false);
        else if (changed || hasNews() || generation_ != publishedGen_)
            publish(true);
        return;
    }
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
    // What is left of the tick's budget goes to the runs that lag.
    if (runs_.catchingUp())
        catchUp(std::max(Clock::duration(kFastSlice) - (Clock::now() - start),
                         Clock::duration(std::chrono::milliseconds(2))));
    publish(changed || !running_.load());
}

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
