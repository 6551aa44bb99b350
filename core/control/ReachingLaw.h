#pragma once
/// @file ReachingLaw.h
/// The pieces every sliding-mode law shares: the signed power of the terminal
/// surfaces and the reaching law of eq. (18). Sharing them keeps the comparison fair.

#include <cmath>

#include "control/ControlParams.h"
#include "control/Controller.h"
#include "dynamics/Types.h"

namespace sa {

/// a^p for a ≥ 0. The exponents the default gains produce (α = 2, β = 3/2: 1, 2, 1/2,
/// 3/2) take a product or a square root, equal to std::pow up to rounding and several
/// times cheaper; every other exponent goes to std::pow.
inline double absPow(double a, double p) {
    if (p == 1.0) return a;
    if (p == 2.0) return a * a;
    if (p == 0.5) return std::sqrt(a);
    if (p == 1.5) return a * std::sqrt(a);
    return std::pow(a, p);
}

/// |x|^p sign(x), with 0 at x = 0 for every p > 0.
inline double signedPow(double x, double p) {
    if (x == 0.0) return 0.0;
    return std::copysign(absPow(std::abs(x), p), x);
}

/// The switching function sw applied to each joint's sliding variable.
Vec2 switchingVector(SwitchingKind kind, const Vec2& S, double phi);

/// The bracket of eq. (18), per joint: k₀₁ Sᵢ + (k₀₂ + a₀ + a₁‖q‖ + a₂‖q̇‖²) wᵢ, with w the
/// switching function of S. The switching control is Γs = −M̂ times this.
Vec2 reachingLaw(const ReachingParams& r, const Vec2& S, const Vec2& w, const ArmState& x);

/// What every sliding-mode law computes once it has its sliding variable S and the
/// error acceleration ë_eq that keeps Ṡ = 0: Γe = M̂(q̈d + ë_eq) + Ĉq̇ + Ĝ (the equivalent
/// control, eq. 12 for the NFTSMC) and Γs = −M̂[k₀₁ S + K w] (eq. 18), w = sw(S).
ControlOutput slidingModeControl(const NominalTerms& m, const ReachingParams& r, const ArmState& x,
                                 const ReferenceSample& ref, const Vec2& S, const Vec2& ddeEq,
                                 const Vec2& w);

/// S and ë_eq of one joint, for a law that computes both at once: they share a power of
/// |e| or |ė|, and one std::pow is most of a step's cost of such a law.
struct JointSurface {
    double S = 0.0;
    double ddeEq = 0.0;
};

/// compute() of a law whose S and ë_eq are per-joint functions of (e, ė): Law provides
/// static slidingSurface(surface, e, ė), equivalentErrorAcceleration(surface, e, ė) and
/// layerWidth(p), and may provide jointSurface(surface, e, ė) giving both at once. The
/// nftsmc, tsmc and ntsmc laws differ only in those.
template <class Law, class Surface>
ControlOutput perJointSlidingMode(const Surface& surface, const ControlParams& p,
                                  const NominalModel& model, const ArmState& x,
                                  const ReferenceSample& r) {
    Vec2 S, ddeEq;
    for (int i = 0; i < 2; ++i) {
        const double e = x.q(i) - r.q(i), de = x.dq(i) - r.dq(i);
        if constexpr (requires { Law::jointSurface(surface, e, de); }) {
            const JointSurface j = Law::jointSurface(surface, e, de);
            S(i) = j.S;
            ddeEq(i) = j.ddeEq;
        } else {
            S(i) = Law::slidingSurface(surface, e, de);
            ddeEq(i) = Law::equivalentErrorAcceleration(surface, e, de);
        }
    }
    const Vec2 w = switchingVector(p.controller.switching, S, Law::layerWidth(p));
    return slidingModeControl(model.evaluate(x.q, x.dq), p.reaching, x, r, S, ddeEq, w);
}

/// The reaching law's gain on w: k₀₂ + a₀ + a₁‖q‖ + a₂‖q̇‖² (eqs. 8, 18).
double switchingGain(const ReachingParams& r, const ArmState& x);

}  // namespace sa
