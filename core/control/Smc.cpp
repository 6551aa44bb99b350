#include "control/Smc.h"

#include <stdexcept>

#include "control/ReachingLaw.h"

namespace sa {

Smc::Smc(const ControlParams& p, std::shared_ptr<const NominalModel> model)
    : params_(p), model_(std::move(model)) {
    if (!model_) throw std::invalid_argument("Smc: no nominal model");
}

double Smc::layerWidth(const ControlParams& p) {
    return p.linear.lambda * p.controller.boundaryLayer;  // s = ė + λe at e = φ, ė = 0
}

ControlOutput Smc::compute(const ArmState& x, const ReferenceSample& r, double) const {
    const double lambda = params_.linear.lambda;
    const Vec2 de = x.dq - r.dq;
    const Vec2 S = de + lambda * (x.q - r.q);
    // ṡ = ë + λė = 0 gives ë = −λė.
    const Vec2 w = switchingVector(params_.controller.switching, S, layerWidth(params_));
    return slidingModeControl(model_->evaluate(x.q, x.dq), params_.reaching, x, r, S, -lambda * de,
                              w);
}

}  // namespace sa
