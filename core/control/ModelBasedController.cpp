#include "control/ModelBasedController.h"

#include <stdexcept>
#include <string>

namespace sa {

ModelBasedController::ModelBasedController(ControllerKind kind, const ControlParams& p,
                                           std::shared_ptr<const NominalModel> model)
    : kind_(kind), params_(p), model_(std::move(model)) {
    if (!model_) throw std::invalid_argument(std::string(toString(kind)) + ": no nominal model");
}

void ModelBasedController::setModel(std::shared_ptr<const NominalModel> model) {
    if (!model) throw std::invalid_argument(std::string(toString(kind_)) + ": no nominal model");
    model_ = std::move(model);
}

}  // namespace sa
