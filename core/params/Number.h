#pragma once
/// @file Number.h
/// Doubles as text, for messages and for files: every form reads back (strtod) to the
/// same bits, so a printed value always lies on the side of a bound it is said to.

#include <charconv>
#include <cmath>
#include <string>

namespace sa {

/// How a double is written; both forms are the shortest digits that round-trip.
enum class NumberForm {
    /// Positional from 1e-4 up to 1e16 ("100000", "0.0001", "3.141592653589793"),
    /// scientific beyond; "nan" for any NaN. For messages.
    Readable,
    /// The fewest characters, std::to_chars' own choice ("1e+05", "0.001"). What the
    /// CSV and JSON files hold: changing it changes every output file.
    Shortest,
};

/// Appends v to out in the given form.
inline void appendNumber(std::string& out, double v, NumberForm form = NumberForm::Readable) {
    char buf[32];
    std::to_chars_result r{};
    const double a = std::abs(v);
    if (form == NumberForm::Shortest) {
        r = std::to_chars(buf, buf + sizeof buf, v);
    } else if (std::isnan(v)) {
        out += "nan";
        return;
    } else if (a == 0.0 || (a >= 1e-4 && a < 1e16)) {
        r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
    } else {
        r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
    }
    out.append(buf, r.ptr);
}

/// v in the given form, e.g. "nftsmc.beta = " + number(beta).
inline std::string number(double v, NumberForm form = NumberForm::Readable) {
    std::string s;
    appendNumber(s, v, form);
    return s;
}

}  // namespace sa
