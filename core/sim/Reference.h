#pragma once
/// @file Reference.h
/// Desired trajectories q_d(t) with analytic first and second derivatives.

#include <span>
#include <string_view>

#include "control/Controller.h"
#include "params/EnumNames.h"
#include "params/Param.h"

namespace sa {

enum class ReferenceKind {
    PaperSine,  ///< "sine": q1d = A1 sin(ωt), q2d = A2 cos(ωt) (Figs. 4–6 with A = ω = 1)
    Square,     ///< "square": ±A_i of period 2π/ω with quintic edges of riseTime (Fig. 7);
                ///< the rising edge starts at t = kT, the falling one at t = kT + T/2
    Step,       ///< "step": one quintic edge of riseTime, from the initial pose at t = 0 to (step1,
                ///< step2)
    SumOfSines,  ///< "sines": A (sin ωt + ½ sin 2ωt + ¼ sin 3ωt) per joint, phase-shifted
};

/// The names of the references in scenario files.
inline constexpr auto kReferenceNames = enumNames<ReferenceKind>({
    {ReferenceKind::PaperSine, "sine", "Sine and cosine (the paper's)"},
    {ReferenceKind::Square, "square", "Square wave, smooth edges"},
    {ReferenceKind::Step, "step", "One smooth step"},
    {ReferenceKind::SumOfSines, "sines", "Sum of three sines"},
});

std::string_view toString(ReferenceKind k);
/// Parses a name of kReferenceNames; returns false otherwise.
bool parseReference(std::string_view s, ReferenceKind& out);

struct ReferenceParams {
    ReferenceKind kind = ReferenceKind::PaperSine;
    double amplitude1 = 1.0;  ///< rad
    double amplitude2 = 1.0;  ///< rad
    double frequency = 1.0;   ///< ω, rad/s (sine, sines); the square's period is 2π/ω
    double riseTime = 0.5;    ///< s, duration of each smooth edge (square, step), starting at t = 0
    double step1 = 0.5;       ///< rad, target of joint 1 (step)
    double step2 = -0.5;      ///< rad, target of joint 2 (step)

    static std::span<const Field<ReferenceParams>> fields();
    static std::span<const ChoiceField<ReferenceParams>> choices();
    /// riseTime fits in half a period of the square wave.
    void check(std::string_view section) const;
    /// True when the field or choice `name` has an effect with the kind of trajectory
    /// (the step's targets only for a step); the window hides the ones that have none.
    [[nodiscard]] bool uses(std::string_view name) const;

    bool operator==(const ReferenceParams&) const = default;
};

/// q_d(t), q̇_d(t), q̈_d(t); the step starts from q = 0.
ReferenceSample evaluateReference(const ReferenceParams& p, double t);
/// q_d(t), q̇_d(t), q̈_d(t); the step starts from `start` (the initial pose), the
/// other kinds ignore it.
ReferenceSample evaluateReference(const ReferenceParams& p, double t, const Vec2& start);

/// The quintic smoothstep 10u³ − 15u⁴ + 6u⁵ on [0, 1] and its first two
/// derivatives in u; 0 and 1 outside. C²: s′ and s″ vanish at both ends.
struct Smoothstep {
    double s, ds, dds;
};
Smoothstep smoothstep(double u);

}  // namespace sa
