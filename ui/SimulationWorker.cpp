#include "SimulationWorker.h"

#include <algorithm>

#include "params/Param.h"

namespace sa::ui {

namespace {
// The worker wakes this often while running: the loop then steps every control
// period that wall time × speed says is due. Paused, it sleeps until a request
// (settings, Step, Reset, Run) wakes it.
constexpr int kRunningTickMs = 1;
// "As fast as possible" steps for this long, then returns to the event loop so
// quit(), the mailbox and publishing stay responsive.
constexpr auto kFastSlice = std::chrono::milliseconds(8);
// A paced tick never steps for longer than this; the stall rule does the rest.
constexpr auto kPacedBudget = std::chrono::milliseconds(20);
// Steps taken between two looks at the clock.
constexpr long kStepsPerClockRead = 64;

double seconds(SampleBatch::Clock::time_point t) {
    return std::chrono::duration<double>(t.time_since_epoch()).count();
}
}  // namespace

// The Simulation records nothing itself (cap 0): the window keeps the whole run
// in its RunHistory, so the samples are not held twice.
SimulationWorker::SimulationWorker(const Scenario& s) : sim_(s, 0) {
    qRegisterMetaType<sa::ui::SampleBatch>();
    pending_.reset = true;
}

SimulationWorker::~SimulationWorker() = default;

quint64 SimulationWorker::submit(const Scenario& s) {
    std::lock_guard lock(mailboxMutex_);
    mailbox_ = s;
    const quint64 gen = posted_.load() + 1;
    posted_.store(gen);
    mailboxFull_.store(true, std::memory_order_release);
    wake();
    return gen;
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
    std::optional<Scenario> s;
    quint64 gen = 0;
    {
        std::lock_guard lock(mailboxMutex_);
        s.swap(mailbox_);
        mailboxFull_.store(false, std::memory_order_relaxed);
        gen = posted_.load();
    }
    if (!s) return;
    try {
        sim_.setScenario(*s);
    } catch (const ValidationError& e) {
        emit settingsRefused(QString::fromUtf8(e.what()));
    }
    generation_ = gen;
    appliedAt_ = Clock::now();
}

bool SimulationWorker::canStep() {
    // Settings posted since the last step act from the next one; a longer
    // loop.duration among them lets a finished run go on.
    if (mailboxFull_.load(std::memory_order_acquire)) applyMailbox();
    return sim_.status() == RunStatus::Running;
}

void SimulationWorker::stepOnce() {
    // As the headless run: no step past loop.duration, and none after a divergence.
    if (!canStep()) {
        running_.store(false);
        return;
    }
    pending_.samples.push_back(sim_.step());
    const double stop = stopAt_.load();
    if (sim_.finished() || (stop >= 0.0 && sim_.time() >= stop - 0.5 * sim_.dt()))
        running_.store(false);
    if (sim_.status() == RunStatus::Diverged) {
        running_.store(false);
        emit diverged(QString::fromStdString(sim_.divergenceMessage()));
    }
}

void SimulationWorker::publish(bool force) {
    const auto now = Clock::now();
    if (!force && (pending_.samples.empty() ||
                   now - lastPublish_ < std::chrono::duration<double>(kPublishSeconds)))
        return;
    pending_.time = sim_.time();
    pending_.steps = sim_.stepCount();
    pending_.dt = sim_.dt();
    pending_.metrics = sim_.metrics().joints();
    pending_.current = sim_.lastSample();
    pending_.status = sim_.status();
    pending_.applied = sim_.scenario();
    pending_.generation = generation_;
    pending_.appliedAt = appliedAt_;
    emit batchReady(std::move(pending_));
    pending_ = SampleBatch{};
    publishedGen_ = generation_;
    lastPublish_ = now;
}

void SimulationWorker::tick() {
    wakePosted_.store(false);
    if (!timer_) return;  // not started: start() ticks once it is
    bool changed = false;
    if (resetRequested_.exchange(false)) {
        if (mailboxFull_.load()) applyMailbox();  // a reset applies the latest settings
        sim_.reset();
        pending_.samples.clear();
        pending_.reset = true;
        pacer_.restart();
        changed = true;
    }
    // A finished or diverged run does not go on; the batch tells the window so.
    if (running_.load() && !canStep()) {
        running_.store(false);
        changed = true;
    }
    if (!running_.load()) {
        timer_->stop();
        wasRunning_ = false;
        for (int n = stepsRequested_.exchange(0); n > 0; --n) stepOnce();
        if (mailboxFull_.load()) applyMailbox();  // so a paused window sees its settings applied
        if (changed || !pending_.samples.empty() || generation_ != publishedGen_) publish(true);
        return;
    }
    if (!timer_->isActive()) timer_->start();
    stepsRequested_.store(0);
    if (!wasRunning_) pacer_.restart();
    wasRunning_ = true;

    const double speed = speed_.load();
    const auto start = Clock::now();
    const auto budget = speed == kAsFastAsPossible ? kFastSlice : kPacedBudget;
    const long due = pacer_.due(seconds(start), sim_.time(), sim_.dt(), speed);
    for (long done = 0; done < due && running_.load();) {
        const long chunk = std::min(due - done, kStepsPerClockRead);
        for (long i = 0; i < chunk && running_.load(); ++i) stepOnce();
        done += chunk;
        if (Clock::now() - start >= budget) break;
    }
    publish(changed || !running_.load());
}

SimulationThread::SimulationThread(const Scenario& s) : worker_(new SimulationWorker(s)) {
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
