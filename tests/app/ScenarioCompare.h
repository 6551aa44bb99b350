#pragma once
// Field-by-field comparison of two scenarios through the parameter tables.

#include <string>

#include "sim/Scenario.h"

namespace sa::test {

/// "" when every field and choice of a and b is equal (bitwise for numbers),
/// else the first differing "section.name".
inline std::string firstDifference(const Scenario& a, const Scenario& b) {
    std::string diff;
    forEachSection(a, [&](std::string_view name, const auto& sa) {
        forEachSection(b, [&](std::string_view nameB, const auto& sb) {
            if constexpr (std::is_same_v<decltype(sa), decltype(sb)>) {
                if (name != nameB || !diff.empty()) return;
                using T = std::remove_cvref_t<decltype(sa)>;
                for (const auto& f : T::fields())
                    if (f.get(sa) != f.get(sb) && diff.empty()) diff = qualified(name, f.info.name);
                for (const auto& c : T::choices())
                    if (c.get(sa) != c.get(sb) && diff.empty()) diff = qualified(name, c.name);
            }
        });
    });
    return diff;
}

}  // namespace sa::test
