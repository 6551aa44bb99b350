#pragma once
/// @file Scenario.h
/// Everything a run needs, as one plain struct; `{}` is the default scenario.

#include <span>
#include <string_view>

#include "control/ControlParams.h"
#include "dynamics/ArmParams.h"
#include "dynamics/Plant.h"
#include "fuzzy/FuzzyNominalModel.h"
#include "sim/Disturbance.h"
#include "sim/Reference.h"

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

    bool operator==(const LoopParams&) const = default;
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
    LoopParams loop;
    FuzzyModelParams fuzzy;
    ControlParams control;

    bool operator==(const Scenario&) const = default;
};

/// Validates every section; throws ValidationError naming "section.field".
void validate(const Scenario& s);

/// Applies fn(sectionName, sectionStruct&) to every parameter struct of a scenario,
/// in file order. The scenario reader, the writer and the window's panels use it,
/// so a new section is added here only.
template <class Sc, class Fn>
void forEachSection(Sc& s, Fn&& fn) {
    fn("arm", s.arm);
    fn("uncertainty", s.uncertainty);
    fn("plant", s.plant);
    fn("initial", s.initial);
    fn("reference", s.reference);
    fn("disturbance", s.disturbance);
    fn("loop", s.loop);
    fn("fuzzy", s.fuzzy);
    fn("controller", s.control.controller);
    fn("reaching", s.control.reaching);
    fn("nftsmc", s.control.nftsmc);
    fn("linear", s.control.linear);
    fn("tsmc", s.control.tsmc);
    fn("ntsmc", s.control.ntsmc);
    fn("ctc", s.control.ctc);
}

}  // namespace sa
