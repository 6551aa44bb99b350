#include "io/JsonWriter.h"

#include <cmath>
#include <cstdio>

#include "params/Number.h"

namespace sa::io {

std::string jsonQuoted(std::string_view s) {
    std::string out = "\"";
    for (const char c : s) {
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\t':
                out += "\\t";
                break;
            case '\r':
                out += "\\r";
                break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
                    out += buf;
                } else {
                    out += c;  // UTF-8 passes through unchanged
                }
        }
    }
    out += '"';
    return out;
}

void JsonWriter::newline() {
    out_ += '\n';
    out_.append(2 * stack_.size(), ' ');
}

void JsonWriter::beforeValue() {
    if (afterKey_) {
        afterKey_ = false;
        return;
    }
    if (!stack_.empty()) {
        if (stack_.back().count++ > 0) out_ += ',';
        newline();
    }
}

void JsonWriter::key(std::string_view k) {
    if (stack_.back().count++ > 0) out_ += ',';
    newline();
    out_ += jsonQuoted(k);
    out_ += ": ";
    afterKey_ = true;
}

void JsonWriter::beginObject() {
    beforeValue();
    out_ += '{';
    stack_.push_back({true, 0});
}

void JsonWriter::endObject() {
    const bool empty = stack_.back().count == 0;
    const bool object = stack_.back().object;
    stack_.pop_back();
    if (!empty) newline();
    out_ += object ? '}' : ']';
}

void JsonWriter::beginArray() {
    beforeValue();
    out_ += '[';
    stack_.push_back({false, 0});
}

void JsonWriter::endArray() {
    endObject();
}

void JsonWriter::value(double v) {
    beforeValue();
    if (std::isfinite(v))
        appendNumber(out_, v, NumberForm::Shortest);
    else
        out_ += "null";
}

void JsonWriter::value(bool v) {
    beforeValue();
    out_ += v ? "true" : "false";
}

void JsonWriter::value(std::string_view s) {
    beforeValue();
    out_ += jsonQuoted(s);
}

void JsonWriter::null() {
    beforeValue();
    out_ += "null";
}

QByteArray JsonWriter::bytes() const {
    QByteArray b(out_.data(), static_cast<qsizetype>(out_.size()));
    b += '\n';
    return b;
}

}  // namespace sa::io
