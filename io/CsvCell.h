#pragma once
/// @file CsvCell.h
/// A text cell of a CSV file (RFC 4180): quoted when it holds a comma, a quote or a
/// line break, with its quotes doubled.

#include <string>
#include <string_view>

namespace sa::io {

inline void appendCsvCell(std::string& out, std::string_view text) {
    if (text.find_first_of(",\"\n\r") == std::string_view::npos) {
        out += text;
        return;
    }
    out += '"';
    for (const char c : text) {
        if (c == '"') out += '"';
        out += c;
    }
    out += '"';
}

}  // namespace sa::io
