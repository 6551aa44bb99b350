#pragma once
/// @file Simulation.h
/// The fixed-step loop: sensor, reference, controller, torque limit, actuator, zero-order
/// hold, plant (with its friction and payload event), metrics, recorder.

#include <memory>
#include <string>

#include "control/Controller.h"
#include "dynamics/Plant.h"
#include "sim/Actuator.h"
#include "sim/Disturbance.h"
#include "sim/Metrics.h"
#include "sim/Recorder.h"
#include "sim/Scenario.h"
#include "sim/Sensor.h"
#include "sim/Snapshot.h"

namespace sa {

/// Why a run stopped, if it did.
enum class RunStatus { Running, Finished, Diverged };

/// One run of a scenario. Owns the plant and the controller; not thread-safe:
/// one thread steps it (the window's worker or the command line).
class Simulation {
  public:
    /// Validates s (throws ValidationError) and builds plant and controller.
    explicit Simulation(const Scenario& s, std::size_t recordCap = Recorder::kDefaultCap);
    /// A run that goes on from a snapshot: as Simulation(s.scenario) then restore(s), with
    /// plant and controller built once. Throws as restore() does.
    explicit Simulation(const Snapshot& s, std::size_t recordCap = Recorder::kDefaultCap);
    ~Simulation();

    /// Back to t = 0 at the initial state; applies every setting, including
    /// those that need a reset (plant, initial state, rate).
    void reset();

    /// Takes a new scenario. Gains, switching, disturbance, reference, uncertainty,
    /// torque limit, the fuzzy model, friction, the payload event, the actuator and the
    /// sensor's noise, resolution and cut-off act from the next step, and the controller keeps
    /// its internal state unless the law itself changes; plant kind, substeps,
    /// initial state, rate, the sensor's delay, velocity source and seed, and the
    /// disturbance's seed wait for reset(). Throws ValidationError and keeps the
    /// old settings when s is invalid.
    void setScenario(const Scenario& s);
    [[nodiscard]] const Scenario& scenario() const { return pending_; }
    /// The settings the loop runs now (scenario() less the reset-only fields still waiting).
    [[nodiscard]] const Scenario& activeScenario() const { return active_; }

    /// The run as it stands between two steps, as a value (docs/model.md §9).
    [[nodiscard]] Snapshot snapshot() const;
    /// Puts the run back exactly to s: the active and the pending settings become
    /// s.scenario, plant, controller, metrics and time are s's, and the next step() is bit
    /// for bit the one that followed s. The recorder is left empty (the history before s
    /// belongs to the caller) and records from the restored step on. Branching is
    /// restore(s), then setScenario(changed). Throws ValidationError (s.scenario invalid) or
    /// std::invalid_argument (a state that does not fit its plant or law) and then keeps
    /// the run as it was.
    void restore(const Snapshot& s);

    /// One control period; returns the sample recorded for it. Does nothing once
    /// the run diverged. Does not stop at the scenario's duration: see finished().
    const Sample& step();
    /// Steps until the duration is reached or the run diverges.
    RunStatus runToEnd();

    [[nodiscard]] double time() const { return t_; }
    [[nodiscard]] double dt() const { return dt_; }
    [[nodiscard]] long stepCount() const { return steps_; }
    /// Number of control steps in the scenario's duration.
    [[nodiscard]] long totalSteps() const;
    [[nodiscard]] bool finished() const { return steps_ >= totalSteps(); }
    [[nodiscard]] RunStatus status() const;
    /// When diverged: the time and the state, in words.
    [[nodiscard]] const std::string& divergenceMessage() const { return message_; }

    [[nodiscard]] ArmState state() const;
    [[nodiscard]] const Controller& controller() const { return *controller_; }
    [[nodiscard]] const NominalModel& nominalModel() const { return *model_; }
    [[nodiscard]] const Metrics& metrics() const { return metrics_; }
    [[nodiscard]] const Recorder& recorder() const { return recorder_; }
    [[nodiscard]] const Sample& lastSample() const { return last_; }

  private:
    void rebuildModel();
    // Puts the plant's arm to plantArmAt(active_, t_) when it differs from the one it has.
    void syncPlantArm();

    Scenario active_;   // what the loop runs now
    Scenario pending_;  // latest settings; reset-only fields move to active_ at reset()
    std::unique_ptr<Plant> plant_;
    std::shared_ptr<const NominalModel> model_;
    std::unique_ptr<Controller> controller_;
    Sensor sensor_;
    Actuator actuator_;
    DisturbanceSource disturbance_;
    ArmParams plantArm_;            // the arm the plant has now
    FrictionParams plantFriction_;  // the friction it has now
    bool eventPending_ = false;     // a payload still to come
    Metrics metrics_;
    Recorder recorder_;
    Sample last_;
    double t_ = 0.0;
    double dt_ = 1e-3;
    long steps_ = 0;
    bool diverged_ = false;
    std::string message_;
};

}  // namespace sa
