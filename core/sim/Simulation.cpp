#include "sim/Simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fuzzy/FuzzyNominalModel.h"
#include "sim/LiveSettings.h"

namespace sa {

namespace {

Vec2 startPose(const Scenario& s) {
    return {s.initial.q1, s.initial.q2};
}

ArmState initialState(const Scenario& s) {
    return {{s.initial.q1, s.initial.q2}, {s.initial.dq1, s.initial.dq2}};
}

// The nominal model the scenario's law runs on.
std::shared_ptr<const NominalModel> nominalModelOf(const Scenario& s) {
    if (usesFuzzyModel(s.control.controller.kind))
        return std::make_shared<FuzzyNominalModel>(s.arm, s.fuzzy);
    return std::make_shared<ExactNominalModel>(s.arm);
}

bool stateOk(const ArmState& x, double limit) {
    for (int j = 0; j < 2; ++j) {
        // Written so that NaN fails too.
        if (!(std::abs(x.q[j]) <= limit) || !(std::abs(x.dq[j]) <= limit)) return false;
    }
    return true;
}

// The arm's true state, what the controller measured of it, and the reference it tracked,
// with the true error e = q − q_d.
void recordState(Sample& smp, const ArmState& x, const ArmState& measured,
                 const ReferenceSample& r) {
    for (int j = 0; j < 2; ++j) {
        smp.q[j] = x.q[j];
        smp.dq[j] = x.dq[j];
        smp.qd[j] = r.q[j];
        smp.dqd[j] = r.dq[j];
        smp.e[j] = x.q[j] - r.q[j];
        smp.de[j] = x.dq[j] - r.dq[j];
        smp.qMeas[j] = measured.q[j];
        smp.dqMeas[j] = measured.dq[j];
    }
}

}  // namespace

Simulation::Simulation(const Scenario& s, std::size_t recordCap)
    : active_(s), pending_(s), recorder_(recordCap) {
    validate(s);
    reset();
}

Simulation::Simulation(const Snapshot& s, std::size_t recordCap)
    : active_(s.scenario), pending_(s.scenario), recorder_(recordCap) {
    restore(s);
}

Simulation::~Simulation() = default;

long Simulation::totalSteps() const {
    return active_.loop.stepCount();
}

RunStatus Simulation::status() const {
    if (diverged_) return RunStatus::Diverged;
    return finished() ? RunStatus::Finished : RunStatus::Running;
}

ArmState Simulation::state() const {
    return plant_->state();
}

void Simulation::rebuildModel() {
    model_ = nominalModelOf(active_);
}

void Simulation::syncPlantArm() {
    const ArmParams want = plantArmAt(active_, t_);
    if (want != plantArm_) {
        plant_->setArm(want);
        plantArm_ = want;
    }
    eventPending_ = active_.event.payload != 0.0 && t_ < active_.event.time;
}

void Simulation::reset() {
    active_ = pending_;
    dt_ = 1.0 / active_.loop.rate;
    plantArm_ = plantArmAt(active_, 0.0);
    eventPending_ = active_.event.payload != 0.0 && 0.0 < active_.event.time;
    plant_ = makePlant(active_.plant, plantArm_, active_.friction);
    plantFriction_ = active_.friction;
    plant_->reset(initialState(active_));
    sensor_.reset(active_.sensor, dt_, initialState(active_));
    actuator_.reset(active_.actuator);
    disturbance_.reset(active_.disturbance, dt_);
    rebuildModel();
    controller_ = makeController(active_.control, model_);
    controller_->reset();
    metrics_ = Metrics(active_.loop.settleWindow, active_.loop.settleTolerance);
    recorder_.clear();
    recorder_.reserve(static_cast<std::size_t>(totalSteps()));
    t_ = 0.0;
    steps_ = 0;
    diverged_ = false;
    message_.clear();

    // Before the first step, lastSample() shows the initial state against the reference.
    last_ = Sample{};
    const ArmState x = plant_->state();
    const ReferenceSample r = evaluateReference(active_.reference, 0.0, startPose(active_));
    recordState(last_, x, x, r);
}

void Simulation::setScenario(const Scenario& s) {
    validate(s);  // throws before anything changes

    // What waits for reset() stays as it runs (the plant is built only there).
    const ArmParams armBefore = active_.arm;
    const ControllerKind kindBefore = active_.control.controller.kind;
    const FuzzyModelParams fuzzyBefore = active_.fuzzy;
    pending_ = s;
    takeLiveSettings(active_, s);

    const bool armChanged = active_.arm != armBefore;
    const bool kindChanged = active_.control.controller.kind != kindBefore;
    const bool modelChanged = kindChanged || armChanged || active_.fuzzy != fuzzyBefore;

    syncPlantArm();  // a new arm, uncertainty or payload
    if (active_.friction != plantFriction_) {
        plant_->setFriction(active_.friction);
        plantFriction_ = active_.friction;
    }
    sensor_.setParams(active_.sensor, dt_);
    actuator_.setParams(active_.actuator);
    if (modelChanged) rebuildModel();
    if (kindChanged) {
        controller_ = makeController(active_.control, model_);  // a new law starts afresh
    } else {
        // The same law keeps its internal state (integral, adaptive parameters): only a
        // field whose table says needsReset waits for reset(), and liveSettings held it.
        if (modelChanged) controller_->setModel(model_);
        controller_->setParams(active_.control);
    }
}

Snapshot Simulation::snapshot() const {
    return Snapshot{.scenario = active_,
                    .t = t_,
                    .step = steps_,
                    .diverged = diverged_,
                    .message = message_,
                    .plant = plant_->saveState(),
                    .controller = controller_->saveState(),
                    .sensor = sensor_.saveState(),
                    .actuator = actuator_.saveState(),
                    .disturbance = disturbance_.saveState(),
                    .metrics = metrics_,
                    .last = last_};
}

void Simulation::restore(const Snapshot& s) {
    validate(s.scenario);
    // Build everything first, so that a refused snapshot leaves the run as it was.
    const Scenario& sc = s.scenario;
    const double dt = 1.0 / sc.loop.rate;
    const ArmParams arm = plantArmAt(sc, s.t);
    auto plant = makePlant(sc.plant, arm, sc.friction);
    plant->loadState(s.plant);
    auto model = nominalModelOf(sc);
    auto controller = makeController(sc.control, model);
    controller->loadState(s.controller);
    Sensor sensor;
    sensor.reset(sc.sensor, dt, initialState(sc));
    sensor.loadState(s.sensor);
    Actuator actuator;
    actuator.reset(sc.actuator);
    actuator.loadState(s.actuator);
    DisturbanceSource disturbance;
    disturbance.reset(sc.disturbance, dt);
    disturbance.loadState(s.disturbance);

    active_ = sc;
    pending_ = sc;
    dt_ = dt;
    plant_ = std::move(plant);
    plantArm_ = arm;
    plantFriction_ = sc.friction;
    eventPending_ = sc.event.payload != 0.0 && s.t < sc.event.time;
    model_ = std::move(model);
    controller_ = std::move(controller);
    sensor_ = std::move(sensor);
    actuator_ = actuator;
    disturbance_ = disturbance;
    metrics_ = s.metrics;
    recorder_.clear();
    recorder_.reserve(static_cast<std::size_t>(std::max(0L, totalSteps() - s.step)));
    t_ = s.t;
    steps_ = s.step;
    diverged_ = s.diverged;
    message_ = s.message;
    last_ = s.last;
}

const Sample& Simulation::step() {
    if (diverged_) return last_;

    // The payload arrives at the first step at or after its time (docs/model.md §10).
    if (eventPending_ && t_ >= active_.event.time) syncPlantArm();

    const ArmState x = plant_->state();
    // The law sees the sensor's reading; the metrics keep the true state.
    const ArmState xm = sensor_.measure(x);
    const ReferenceSample r = evaluateReference(active_.reference, t_, startPose(active_));
    const ControlOutput out = controller_->compute(xm, r, t_);
    const Vec2 stateNorm = controller_->stateNorm();
    Vec2 tau = out.torque;
    // The limit clamps the command; the drive's lag and rate limit keep within it.
    const double limit = active_.loop.torqueLimit;
    if (limit > 0.0) tau = tau.cwiseMax(-limit).cwiseMin(limit);
    controller_->advance(xm, r, tau, dt_);  // once per control step, with the held command
    const Vec2 d = disturbance_.next(active_.disturbance, t_, dt_);
    const Vec2 applied = actuator_.apply(tau, dt_);

    // Zero-order hold: the drive's mean torque + Γ_ext acts on the plant for the period.
    plant_->advance(applied + d, dt_);

    Sample& smp = last_;
    smp.t = t_;
    recordState(smp, x, xm, r);
    for (int j = 0; j < 2; ++j) {
        smp.tau[j] = tau[j];
        smp.tauApplied[j] = applied[j];
        smp.tauEq[j] = out.equivalent[j];
        smp.tauSw[j] = out.switching[j];
        smp.s[j] = out.sliding[j];
        smp.dist[j] = d[j];
        smp.stateNorm[j] = stateNorm[j];
    }
    recorder_.add(smp);
    metrics_.add(smp, dt_);
    ++steps_;
    // From the step count, so that t does not drift by rounding over long runs.
    t_ = static_cast<double>(steps_) * dt_;

    const ArmState after = plant_->state();
    if (!stateOk(after, active_.loop.divergeLimit)) {
        diverged_ = true;
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "diverged at t = %.3f s: q = (%.6g, %.6g), dq = (%.6g, %.6g)", t_, after.q[0],
                      after.q[1], after.dq[0], after.dq[1]);
        message_ = buf;
    }
    return last_;
}

RunStatus Simulation::runToEnd() {
    while (!diverged_ && !finished()) step();
    return status();
}

}  // namespace sa
