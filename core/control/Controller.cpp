#include "control/Controller.h"

#include <stdexcept>
#include <string>

#include "control/ControllerRegistry.h"

namespace sa {

void Controller::expectStateSize(std::span<const double> state, std::size_t n) const {
    if (state.size() == n) return;
    throw std::invalid_argument("controller " + std::string(toString(kind())) + ": a state of " +
                                std::to_string(state.size()) + " numbers, expected " +
                                std::to_string(n));
}

}  // namespace sa
