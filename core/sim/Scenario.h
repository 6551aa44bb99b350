#pragma once
/// @file Scenario.h
/// Everything a run needs, as one plain struct; `{}` is the default scenario.

#include <span>
#include <string_view>
#include <type_traits>

#include "control/ControlParams.h"
#include "control/ControllerRegistry.h"
#include "dynamics/ArmParams.h"
#include "dynamics/Friction.h"
#include "dynamics/Plant.h"
#include "fuzzy/FuzzyNominalModel.h"
#include "sim/Actuator.h"
#include "sim/Disturbance.h"
#include "sim/Reference.h"
#include "sim/Sensor.h"

namespace sa {

/// The initial state q(0), q̇(0).
struct InitialState {
    double q1 = 0.2;   ///< rad
    double q2 = 0.8;   ///< rad
    double dq1 = 0.0;  ///< rad/s
    double dq2 = 0.0;  ///< rad/s

    static std::span<const Field<InitialState>> fields();
    static std::span<const ChoiceField<InitialState>> choices() { return {}; }
    void check(std::string_view) const {}

    bool operator==(const InitialState&) const = default;
};

/// The fixed-step loop and its metrics.
struct LoopParams {
    double duration = 20.0;         ///< s
    double rate = 1000.0;           ///< Hz, control rate; the torque is held between steps
    double torqueLimit = 0.0;       ///< N·m per joint; 0 means unlimited
    double settleWindow = 5.0;      ///< s, start of the window for the max-error metric
    double settleTolerance = 0.01;  ///< rad, band for the settling time
    double divergeLimit = 1.0e3;    ///< |q| (rad) or |q̇| (rad/s) beyond which the run is stopped

    static std::span<const Field<LoopParams>> fields();
    static std::span<const ChoiceField<LoopParams>> choices() { return {}; }
    /// duration × rate within the documented cap of steps
    void check(std::string_view section) const;
    /// The run's control steps: duration × rate rounded to the nearest whole number
    /// (halves away from zero), so a run ends at stepCount() / rate, which differs
    /// from duration when duration is not a whole number of control periods.
    [[nodiscard]] long stepCount() const;
    /// Empty when duration is a whole number of control periods; otherwise one line
    /// saying what ran instead ("... 1.5 control periods; ran 2 steps, to t = 0.002 s").
    [[nodiscard]] std::string roundingNote() const;

    bool operator==(const LoopParams&) const = default;
};

/// A change of the plant during the run that the controller is not told of: a payload added
/// at the tip of link 2 (docs/model.md §10).
struct EventParams {
    double time = 0.0;     ///< s, from the first control step with t ≥ time
    double payload = 0.0;  ///< kg added to the plant's m₂; 0 = no event

    static std::span<const Field<EventParams>> fields();
    static std::span<const ChoiceField<EventParams>> choices() { return {}; }
    void check(std::string_view) const {}
    [[nodiscard]] bool uses(std::string_view name) const {
        return name != "time" || payload != 0.0;
    }

    bool operator==(const EventParams&) const = default;
};

/// Maximum number of control steps in one run (duration × rate).
inline constexpr double kMaxSteps = 1.0e8;

/// One run: the arm, the plant, the controller and its gains, the reference and the disturbance.
struct Scenario {
    ArmParams arm;                  ///< nominal parameters (the controller's belief)
    UncertaintyParams uncertainty;  ///< how the plant differs from them
    PlantParams plant;
    InitialState initial;
    ReferenceParams reference;
    DisturbanceParams disturbance;
    SensorParams sensor;      ///< what the controller measures (the ideal sensor by default)
    ActuatorParams actuator;  ///< between command and arm (the ideal drive by default)
    FrictionParams friction;  ///< in the plant's joints (none by default)
    EventParams event;        ///< a payload the controller is not told of (none by default)
    LoopParams loop;
    FuzzyModelParams fuzzy;
    ControlParams control;

    bool operator==(const Scenario&) const = default;
};

/// Validates every section; throws ValidationError naming "section.field".
void validate(const Scenario& s);

/// The plant's true arm at time t: the nominal one perturbed by the uncertainty, with the
/// event's payload on m₂ once t ≥ event.time.
[[nodiscard]] ArmParams plantArmAt(const Scenario& s, double t);

/// One section of a scenario: its key in the files, a title for people, and the path of
/// members that leads to it, so a caller keeps hold of a section instead of finding it
/// by name.
template <auto... Path>
struct Section {
    std::string_view name;
    std::string_view title;

    /// The section inside s; const when s is.
    template <class Sc>
    static constexpr auto& in(Sc& s) {
        // clang-format off
        return (s .* ... .* Path);  // s.*P1.*P2...: a fold over the member path
        // clang-format on
    }
};

/// Calls fn(section) with the Section of every parameter struct of a scenario, in file
/// order. This is the one list of sections: the scenario reader and writer, the schema,
/// the validation and the window's panels follow it, so a new section is one line here
/// (a law's gains: one line of visitControlSections, control/ControlParams.h).
template <class Fn>
constexpr void visitSections(Fn&& fn) {
    using S = Scenario;
    fn(Section<&S::arm>{"arm", "Nominal arm (the controller's model)"});
    fn(Section<&S::uncertainty>{"uncertainty", "Uncertainty"});
    fn(Section<&S::plant>{"plant", "Plant"});
    fn(Section<&S::initial>{"initial", "Initial state"});
    fn(Section<&S::reference>{"reference", "Reference"});
    fn(Section<&S::disturbance>{"disturbance", "Disturbance Γ_ext"});
    fn(Section<&S::sensor>{"sensor", "Sensor (what the controller measures)"});
    fn(Section<&S::actuator>{"actuator", "Actuator (between command and arm)"});
    fn(Section<&S::friction>{"friction", "Joint friction"});
    fn(Section<&S::event>{"event", "Payload event (unknown to the controller)"});
    fn(Section<&S::loop>{"loop", "Loop"});
    fn(Section<&S::fuzzy>{"fuzzy", "Type-2 fuzzy nominal model"});
    // The control part, one section per member of ControlParams (visitControlSections).
    visitControlSections([&](auto section) {
        fn(Section<&S::control, decltype(section)::member>{section.name, section.title});
    });
}

/// The section of ControlParams that `section` is, as a set of one; empty for a section
/// outside the control part (arm, loop, fuzzy, ...).
template <auto First, auto... Rest>
constexpr ControlSections controlSectionOf(Section<First, Rest...>) {
    if constexpr (sizeof...(Rest) == 1 &&
                  std::is_same_v<decltype(First), decltype(&Scenario::control)>)
        return sectionsOf<Rest...>();
    else
        return {};
}

/// Applies fn(sectionName, sectionStruct&) to every parameter struct of a scenario,
/// in file order (visitSections).
template <class Sc, class Fn>
void forEachSection(Sc& s, Fn&& fn) {
    visitSections([&](auto section) { fn(section.name, section.in(s)); });
}

}  // namespace sa
