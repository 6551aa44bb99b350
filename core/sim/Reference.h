#pragma once
/// @file Reference.h
/// Desired trajectories q_d(t) with analytic first and second derivatives.

#include <span>
#include <string_view>

#include "control/Controller.h"
#include "params/Param.h"

namespace sa {

enum class ReferenceKind {
    PaperSine,   ///< "sine": q1d = A1 sin(ωt), q2d = A2 cos(ωt) (Figs. 4–6 with A = ω = 1)
    Square,      ///< "square": a square wave with smooth (quintic) edges (Fig. 7)
    Step,        ///< "step": a smooth step from the initial pose to (step1, step2)
    SumOfSines,  ///< "sines": A (sin ωt + ½ sin 2ωt + ¼ sin 3ωt) per joint, phase-shifted
};

std::string_view toString(ReferenceKind k);
bool parseReference(std::string_view s, ReferenceKind& out);

struct ReferenceParams {
    ReferenceKind kind = ReferenceKind::PaperSine;
    double amplitude1 = 1.0;  ///< rad
    double amplitude2 = 1.0;  ///< rad
    double frequency = 1.0;   ///< ω, rad/s (sine, sines); the square's period is 2π/ω
    double riseTime = 0.5;    ///< s, duration of each smooth edge (square, step)
    double step1 = 0.5;       ///< rad, target of joint 1 (step)
    double step2 = -0.5;      ///< rad, target of joint 2 (step)

    static std::span<const Field<ReferenceParams>> fields();
    static std::span<const ChoiceField<ReferenceParams>> choices();
    /// riseTime fits in half a period of the square wave.
    void check(std::string_view section) const;
};

/// q_d(t), q̇_d(t), q̈_d(t).
ReferenceSample evaluateReference(const ReferenceParams& p, double t);

}  // namespace sa
