#pragma once
/// @file StrictJson.h
/// JSON exactly as RFC 8259 defines it, read into Qt's JSON values. Qt's own reader
/// is lenient (it takes `1.`, `.5`, raw control characters in strings, and merges
/// duplicate keys); this one refuses all of those, with the line and column.

#include <QByteArray>
#include <QJsonValue>

#include <stdexcept>
#include <string>

namespace sa::io {

/// A refused JSON text; what() is one line, e.g. "not valid JSON at line 3, column 7: ...".
class JsonSyntaxError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Deepest nesting of objects and arrays accepted (a scenario nests two levels).
inline constexpr int kMaxJsonDepth = 64;

/// Parses one JSON text (UTF-8) strictly: RFC 8259 grammar, valid UTF-8, no NUL byte,
/// numbers that are finite doubles, no key twice in one object (the message names the
/// key's path and both lines). Throws JsonSyntaxError.
QJsonValue parseStrictJson(const QByteArray& text);

}  // namespace sa::io
