#include "control/Ntsmc.h"

#include "control/ReachingLaw.h"

namespace sa {

Ntsmc::Ntsmc(const ControlParams& p, std::shared_ptr<const NominalModel> model)
    : SurfaceLaw(ControllerKind::Ntsmc, p, std::move(model)) {}

JointSurface Ntsmc::jointSurface(const NtsmcParams& p, double e, double de) {
    // ṡ = ė + (p/q)/b |ė|^(p/q−1) ë = 0; ė = |ė| sign(ė) leaves |ė|^(2−p/q): no singularity.
    // 2 − p/q lies in (0, 1), so the power is positive wherever ė ≠ 0.
    const double a = std::abs(de);
    const double power = absPow(a, 2.0 - p.pq);
    const double surface = de == 0.0 ? 0.0 : std::copysign(a * a / power, de);
    return {e + surface / p.b, -p.b / p.pq * (de == 0.0 ? 0.0 : std::copysign(power, de))};
}

}  // namespace sa
