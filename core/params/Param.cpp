#include "params/Param.h"

#include <cmath>

#include "params/Number.h"

namespace sa {

bool Range::contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (minOpen ? !(v > min) : !(v >= min)) return false;
    if (maxOpen ? !(v < max) : !(v <= max)) return false;
    return true;
}

std::string Range::describe() const {
    // Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
    std::string out(minOpen ? "(" : "[");
    appendNumber(out, min);
    out += ", ";
    appendNumber(out, max);
    out += maxOpen ? ")" : "]";
    return out;
}

ValidationError::ValidationError(std::string field, std::string message)
    : std::invalid_argument(std::move(message)), field_(std::move(field)) {}

std::string qualified(std::string_view section, std::string_view name) {
    if (section.empty()) return std::string(name);
    return std::string(section) + "." + std::string(name);
}

std::string joinOptions(std::span<const std::string_view> options) {
    std::string out;
    for (std::size_t i = 0; i < options.size(); ++i) {
        if (i) out += ", ";
        out += options[i];
    }
    return out;
}

void checkRange(std::string_view section, const ParamInfo& info, double v) {
    const std::string field = qualified(section, info.name);
    if (!std::isfinite(v))
        throw ValidationError(field, field + " = " + number(v) + ": must be a finite number");
    if (!info.range.contains(v))
        throw ValidationError(field,
                              field + " = " + number(v) + ": must lie in " + info.range.describe());
    if (info.integer && v != std::floor(v))
        throw ValidationError(field, field + " = " + number(v) + ": must be a whole number");
}

}  // namespace sa
