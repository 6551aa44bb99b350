#pragma once
/// @file Actuator.h
/// The drive between the controller's command and the torque on the arm: a first-order lag
/// and a rate limit, solved exactly over each control period (docs/model.md §10).

#include <span>
#include <string_view>
#include <vector>

#include "math/Vec.h"
#include "params/Param.h"

namespace sa {

/// The drive's dynamics; the defaults are the paper's ideal actuator (the command, at once).
struct ActuatorParams {
    double timeConstant = 0.0;  ///< s, T of T ȧ = u − a; 0 = no lag
    double rateLimit = 0.0;     ///< N·m/s, bound on |ȧ|; 0 = none

    static std::span<const Field<ActuatorParams>> fields();
    static std::span<const ChoiceField<ActuatorParams>> choices() { return {}; }
    void check(std::string_view) const {}
    [[nodiscard]] bool ideal() const { return timeConstant == 0.0 && rateLimit == 0.0; }

    bool operator==(const ActuatorParams&) const = default;
};

/// What one control period of the drive gives: the torque at its end and its mean over it.
struct ActuatorPeriod {
    double end = 0.0;   ///< a(t + h), N·m
    double mean = 0.0;  ///< (1/h) ∫ a over the period, N·m: what the plant is held at
};

/// The exact solution of ȧ = clamp((u − a)/T, −r, r) (T = 0: a = u unless r limits the
/// rate) from a(0) = a0 with u held for h: saturated, a moves at rate r until |u − a| = rT,
/// then decays to u as e^(−t/T). decayOverH, when ≥ 0, is 1 − e^(−h/T) computed by the caller
/// (the same every period).
ActuatorPeriod actuatorPeriod(const ActuatorParams& p, double a0, double u, double h,
                              double decayOverH = -1.0);

/// The drive of both joints. Its output starts at 0 N·m at t = 0.
class Actuator {
  public:
    void setParams(const ActuatorParams& p) {
        p_ = p;
        ideal_ = p.ideal();
    }
    void reset(const ActuatorParams& p) {
        setParams(p);
        a_ = Vec2::Zero();
    }
    /// Holds the command u for h: returns the mean torque over the period (the plant is held
    /// at it, so its impulse is exact) and steps the output to the period's end.
    Vec2 apply(const Vec2& u, double h) {
        if (ideal_) return u;
        return applyReal(u, h);
    }
    /// The output a at the current sample, N·m.
    [[nodiscard]] const Vec2& output() const { return a_; }

    [[nodiscard]] std::vector<double> saveState() const { return {a_(0), a_(1)}; }
    /// Throws std::invalid_argument unless given two numbers.
    void loadState(std::span<const double> state);

  private:
    Vec2 applyReal(const Vec2& u, double h);
    double decayOver(double h);  // 1 − e^(−h/T), kept while h and T stay

    double cachedH_ = -1.0, cachedT_ = -1.0, cachedDecay_ = -1.0, cachedMeanFactor_ = 0.0;

    ActuatorParams p_;
    bool ideal_ = true;
    Vec2 a_ = Vec2::Zero();
};

}  // namespace sa
