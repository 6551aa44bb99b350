#pragma once
/// @file Number.h
/// Numbers in messages, as params/Param.cpp prints them (internal to core/sim).

#include <cstdio>
#include <string>

namespace sa::detail {

/// v with up to 10 significant digits, e.g. "0.5", "3.141592654".
inline std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

}  // namespace sa::detail
