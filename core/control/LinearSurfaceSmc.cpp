#include "control/LinearSurfaceSmc.h"

#include "control/ReachingLaw.h"

namespace sa {

double LinearSurfaceSmc::layerWidth(const ControlParams& p) {
    return p.linear.lambda * p.controller.boundaryLayer;  // s = ė + λe at e = φ, ė = 0
}

ControlOutput LinearSurfaceSmc::compute(const ArmState& x, const ReferenceSample& r, double) const {
    const ControlParams& p = params();
    const double lambda = p.linear.lambda;
    const Vec2 de = x.dq - r.dq;
    const Vec2 S = de + lambda * (x.q - r.q);
    const double layer = layerWidth(p);
    const Vec2 w(switchingTerm(S(0), layer), switchingTerm(S(1), layer));
    // ṡ = ë + λė = 0 gives ë = −λė.
    return slidingModeControl(model().evaluate(x.q, x.dq), p.reaching, x, r, S, -lambda * de, w);
}

}  // namespace sa
