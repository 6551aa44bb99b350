#include "control/Smc.h"

#include "control/SwitchingFunction.h"

namespace sa {

Smc::Smc(const ControlParams& p, std::shared_ptr<const NominalModel> model)
    : LinearSurfaceSmc(ControllerKind::Smc, p, std::move(model)) {}

double Smc::switchingTerm(double s, double layer) const {
    return switching(params().controller.switching, s, layer);
}

}  // namespace sa
