#pragma once
// A test-local closed loop: the paper's sine reference, a controller sampled at a fixed
// rate with zero-order hold, and classic RK4 on ArmModel as the plant. Independent of
// the Simulation and the plants of core/ so the controllers can be judged on their own.

#include <algorithm>
#include <cmath>

#include "control/Controller.h"
#include "control/ReachingLaw.h"
#include "dynamics/ArmModel.h"

namespace sa::test {

/// q1d = sin t, q2d = cos t (Figs. 4–6).
inline ReferenceSample paperSine(double t) {
    ReferenceSample r;
    r.q = {std::sin(t), std::cos(t)};
    r.dq = {std::cos(t), -std::sin(t)};
    r.ddq = {-std::sin(t), -std::cos(t)};
    return r;
}

/// Γext = 0.2 sin t + 0.1 sin 2t on each joint (section V).
inline Vec2 paperDisturbance(double t) {
    const double d = 0.2 * std::sin(t) + 0.1 * std::sin(2.0 * t);
    return {d, d};
}

struct ClosedLoopCase {
    ArmParams plant;         ///< the true arm (nominal × 1.1 for the uncertain case)
    bool disturbed = false;  ///< add paperDisturbance
    double duration = 20.0;  ///< s
    double rate = 1000.0;    ///< Hz
    int substeps = 4;        ///< RK4 steps per control period
    double settle = 5.0;     ///< s, start of the max-error window
    ArmState x0{{0.2, 0.8}, {0.0, 0.0}};
};

struct ClosedLoopResult {
    Vec2 rms = Vec2::Zero();            ///< sqrt(mean e²) over all samples, per joint (Table I)
    Vec2 maxErrorAfter = Vec2::Zero();  ///< max |e| for t ≥ settle
    Vec2 maxTorque = Vec2::Zero();      ///< max |Γ| over the run
    double maxBoundRatio = 0.0;  ///< max |Dᵢ| / (a₀ + a₁‖q‖ + a₂‖q̇‖²), eq. (8)
    bool finite = true;
};

/// Runs c on the case; `nominal` is the model the controller believes in and
/// `reaching` its bound (only used to report how well eq. (8) holds).
inline ClosedLoopResult runClosedLoop(Controller& c, const ClosedLoopCase& k,
                                      const ArmParams& nominal = {},
                                      const ReachingParams& reaching = {}) {
    const ArmModel plant(k.plant);
    const ArmModel model(nominal);
    ClosedLoopResult res;
    ArmState x = k.x0;
    const double dt = 1.0 / k.rate;
    const double h = dt / k.substeps;
    const long n = std::lround(k.duration * k.rate);
    auto deriv = [&](const ArmState& s, const Vec2& tau, double t) {
        const Vec2 ext = k.disturbed ? paperDisturbance(t) : Vec2::Zero();
        return plant.acceleration(s, tau + ext);
    };
    Vec2 sumSq = Vec2::Zero();
    for (long i = 0; i < n; ++i) {
        const double t = i * dt;
        const ReferenceSample r = paperSine(t);
        const Vec2 e = x.q - r.q;
        sumSq += e.cwiseProduct(e);
        if (t >= k.settle) res.maxErrorAfter = res.maxErrorAfter.cwiseMax(e.cwiseAbs());
        const Vec2 tau = c.compute(x, r, t).torque;  // held for dt: zero-order hold
        c.advance(x, r, tau, dt);                    // the law's state, once per step
        res.maxTorque = res.maxTorque.cwiseMax(tau.cwiseAbs());
        // D of eq. (7): the true acceleration minus the nominal model's, under the same Γ.
        const Vec2 D = deriv(x, tau, t) - model.acceleration(x, tau);
        const double bound =
            reaching.a0 + reaching.a1 * x.q.norm() + reaching.a2 * x.dq.squaredNorm();
        res.maxBoundRatio = std::max(res.maxBoundRatio, D.cwiseAbs().maxCoeff() / bound);
        for (int j = 0; j < k.substeps; ++j) {
            const double ts = t + j * h;
            const Vec2 a1 = deriv(x, tau, ts);
            const ArmState x2{x.q + 0.5 * h * x.dq, x.dq + 0.5 * h * a1};
            const Vec2 a2 = deriv(x2, tau, ts + 0.5 * h);
            const ArmState x3{x.q + 0.5 * h * x2.dq, x.dq + 0.5 * h * a2};
            const Vec2 a3 = deriv(x3, tau, ts + 0.5 * h);
            const ArmState x4{x.q + h * x3.dq, x.dq + h * a3};
            const Vec2 a4 = deriv(x4, tau, ts + h);
            x.q += h / 6.0 * (x.dq + 2.0 * x2.dq + 2.0 * x3.dq + x4.dq);
            x.dq += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
        }
        if (!x.q.allFinite() || !x.dq.allFinite() || x.q.cwiseAbs().maxCoeff() > 1e3) {
            res.finite = false;
            return res;
        }
    }
    res.rms = (sumSq / static_cast<double>(n)).cwiseSqrt();
    return res;
}

}  // namespace sa::test
