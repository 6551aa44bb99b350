#pragma once
/// @file Disturbance.h
/// The external disturbance Γ_ext(t): the paper's sum of two sines (section V), a step, an
/// impulse or band-limited Gaussian noise (docs/model.md §10).

#include <span>
#include <string_view>
#include <vector>

#include "dynamics/Types.h"
#include "math/Random.h"
#include "params/EnumNames.h"
#include "params/Param.h"

namespace sa {

/// The shape of Γ_ext.
enum class DisturbanceKind {
    Sines,    ///< "sines": A (0.2 sin ωt + 0.1 sin 2ωt), the paper's (section V)
    Step,     ///< "step": `level` from `start` on
    Impulse,  ///< "impulse": a pulse of `area` over `width` from `start`
    Noise,    ///< "noise": Gaussian, standard deviation `sigma`, band-limited to `bandwidth`
};

/// The names of the disturbances in scenario files.
inline constexpr auto kDisturbanceNames = enumNames<DisturbanceKind>({
    {DisturbanceKind::Sines, "sines", "Two sines (the paper's)"},
    {DisturbanceKind::Step, "step", "Step"},
    {DisturbanceKind::Impulse, "impulse", "Impulse"},
    {DisturbanceKind::Noise, "noise", "Band-limited Gaussian noise"},
});

std::string_view toString(DisturbanceKind k);
/// Parses a name of kDisturbanceNames; returns false otherwise.
bool parseDisturbance(std::string_view s, DisturbanceKind& out);

/// Γ_ext on each joint; the defaults are the paper's (A = ω = 1).
struct DisturbanceParams {
    DisturbanceKind kind = DisturbanceKind::Sines;
    double amplitude = 1.0;   ///< A, scale of the paper's disturbance (sines)
    double frequency = 1.0;   ///< ω, rad/s (sines)
    double start = 1.0;       ///< s, when the step or the impulse begins
    double level = 1.0;       ///< N·m, the step's height
    double area = 0.1;        ///< N·m·s, the impulse's integral
    double width = 0.01;      ///< s, the impulse's duration
    double sigma = 0.5;       ///< N·m, the noise's standard deviation
    double bandwidth = 10.0;  ///< Hz, the noise's cut-off
    int seed = 1;             ///< seed of the noise's stream

    static std::span<const Field<DisturbanceParams>> fields();
    static std::span<const ChoiceField<DisturbanceParams>> choices();
    void check(std::string_view) const {}
    /// True when the field has an effect with the kind (the window hides the others).
    [[nodiscard]] bool uses(std::string_view name) const;

    bool operator==(const DisturbanceParams&) const = default;
};

/// Γ_ext held over [t, t + dt), N·m, the same on both joints, for every kind but noise: the
/// sines at t (the paper's), the step and the impulse as their mean over the period (so a
/// pulse narrower than a period keeps its area, and an edge inside a period its share).
/// dt = 0 gives the value at t.
Vec2 disturbance(const DisturbanceParams& p, double t, double dt = 0.0);

/// Γ_ext step by step, with the state the noise needs: a first-order (Ornstein–Uhlenbeck)
/// process, independent on each joint, sampled exactly at the control periods and held
/// between them.
class DisturbanceSource {
  public:
    /// Starts the noise's stream afresh from the seed; its first value is a stationary draw.
    void reset(const DisturbanceParams& p, double dt);
    /// Γ_ext held over [t, t + dt); advances the noise by one period.
    Vec2 next(const DisturbanceParams& p, double t, double dt) {
        if (p.kind != DisturbanceKind::Noise) return disturbance(p, t, dt);
        return nextNoise(p, dt);
    }
    [[nodiscard]] std::vector<double> saveState() const;
    /// Throws std::invalid_argument unless given four numbers.
    void loadState(std::span<const double> state);

  private:
    Vec2 nextNoise(const DisturbanceParams& p, double dt);

    Random random_;
    Vec2 x_ = Vec2::Zero();  // the unit-variance process
    double cachedB_ = -1.0, cachedDt_ = -1.0, phi_ = 0.0, kick_ = 1.0;
};

}  // namespace sa
