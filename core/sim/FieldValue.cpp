#include "sim/FieldValue.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>

#include "params/Number.h"

namespace sa {

void checkFieldValue(const ScenarioField& f, double v) {
    const std::size_t dot = f.path.find('.');
    checkRange(std::string_view(f.path).substr(0, dot), f.info, v);
    if (f.info.integer && std::abs(v) > INT_MAX)  // as the file reader: an int must hold it
        throw ValidationError(f.path,
                              f.path + " = " + number(v) + ": too large for a whole number");
}

std::optional<double> parseFieldValue(const ScenarioField& f, std::string_view text,
                                      std::string* why) {
    const auto refuse = [&](const std::string& rule) -> std::optional<double> {
        if (why) *why = rule;
        return std::nullopt;
    };
    while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
    while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
    if (f.flag) {
        if (text == "true") return 1.0;
        if (text == "false") return 0.0;
        return refuse(f.path + " is a switch: must be true or false");
    }
    double v = 0.0;
    // from_chars takes no leading '+'; a sign is part of a number here, as in strtod.
    const std::string_view digits = !text.empty() && text.front() == '+' ? text.substr(1) : text;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (digits.empty() || ec != std::errc{} || end != digits.data() + digits.size() ||
        (digits.front() == '-' && text.front() == '+')) {
        // Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
        std::string rule(1, '\'');
        rule += text;
        rule += "' is not a number";
        return refuse(rule);
    }
    try {
        checkFieldValue(f, v);
    } catch (const ValidationError& e) {
        return refuse(e.what());
    }
    return v;
}

bool FieldsNamed::add(const std::string& path) {
    if (std::find(paths_.begin(), paths_.end(), path) != paths_.end()) return false;
    paths_.push_back(path);
    return true;
}

}  // namespace sa
