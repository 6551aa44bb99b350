#pragma once
/// @file Number.h
/// Doubles as text that reads back to the same bits, for CSV and JSON.

#include <charconv>
#include <string>

namespace sa::io {

/// Appends the shortest decimal form of v that round-trips exactly (std::to_chars).
inline void appendShortest(std::string& out, double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

/// The shortest round-trip form of v.
inline std::string shortest(double v) {
    std::string s;
    appendShortest(s, v);
    return s;
}

}  // namespace sa::io
