#include <stdexcept>

#include "control/ComputedTorque.h"
#include "control/Controller.h"
#include "control/Fsmc.h"
#include "control/Nftsmc.h"
#include "control/Ntsmc.h"
#include "control/Smc.h"
#include "control/Tsmc.h"

namespace sa {

std::unique_ptr<Controller> makeController(const ControlParams& p,
                                           std::shared_ptr<const NominalModel> model) {
    if (!model) throw std::invalid_argument("makeController: no nominal model");
    switch (p.controller.kind) {
        case ControllerKind::NftsmcT2:
        case ControllerKind::Nftsmc:
            return std::make_unique<Nftsmc>(p.controller.kind, p, std::move(model));
        case ControllerKind::Fsmc:
            return std::make_unique<Fsmc>(p, std::move(model));
        case ControllerKind::Tsmc:
            return std::make_unique<Tsmc>(p, std::move(model));
        case ControllerKind::Ntsmc:
            return std::make_unique<Ntsmc>(p, std::move(model));
        case ControllerKind::Smc:
            return std::make_unique<Smc>(p, std::move(model));
        case ControllerKind::Ctc:
            return std::make_unique<ComputedTorque>(p, std::move(model));
    }
    throw std::invalid_argument("makeController: unknown controller kind");
}

}  // namespace sa
