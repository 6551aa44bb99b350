#include "control/Tsmc.h"

#include <algorithm>
#include <cmath>

#include "control/ReachingLaw.h"

namespace sa {

Tsmc::Tsmc(const ControlParams& p, std::shared_ptr<const NominalModel> model)
    : SurfaceLaw(ControllerKind::Tsmc, p, std::move(model)) {}

JointSurface Tsmc::jointSurface(const TsmcParams& p, double e, double de) {
    // ṡ = ë + b γ |e|^(γ−1) ė. At e = 0, pow gives +inf and the cap takes over; the
    // surface's term is 0 there (|e| times an infinite power is not).
    const double a = std::abs(e);
    const double power = std::pow(a, p.gamma - 1.0);
    const double terminal = e == 0.0 ? 0.0 : std::copysign(a * power, e);
    return {de + p.b * terminal, -p.b * p.gamma * std::min(power, p.maxSingular) * de};
}

}  // namespace sa
