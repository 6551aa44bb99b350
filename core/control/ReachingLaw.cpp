#include "control/ReachingLaw.h"

#include "control/SwitchingFunction.h"

namespace sa {

Vec2 switchingVector(SwitchingKind kind, const Vec2& S, double phi) {
    return {switching(kind, S(0), phi), switching(kind, S(1), phi)};
}

double switchingGain(const ReachingParams& r, const ArmState& x) {
    // The bound of eq. (8) uses Euclidean norms of the whole state, the same for both joints.
    return r.k02 + r.a0 + r.a1 * x.q.norm() + r.a2 * x.dq.squaredNorm();
}

Vec2 reachingLaw(const ReachingParams& r, const Vec2& S, const Vec2& w, const ArmState& x) {
    return r.k01 * S + switchingGain(r, x) * w;
}

ControlOutput slidingModeControl(const NominalTerms& m, const ReachingParams& r, const ArmState& x,
                                 const ReferenceSample& ref, const Vec2& S, const Vec2& ddeEq,
                                 const Vec2& w) {
    ControlOutput out;
    out.sliding = S;
    out.equivalent = m.inertia * (ref.ddq + ddeEq) + m.coriolis + m.gravity;
    out.switching = -m.inertia * reachingLaw(r, S, w, x);
    out.torque = out.equivalent + out.switching;
    return out;
}

}  // namespace sa
