#include "io/StrictJson.h"

#include "io/OptionText.h"

#include <QHash>
#include <QJsonArray>
#include <QJsonObject>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

#include <rapidjson/error/en.h>
#include <rapidjson/memorystream.h>
#include <rapidjson/reader.h>

namespace sa::io {

namespace {

// 1-based line and column of a byte offset.
std::string position(const QByteArray& text, qsizetype offset) {
    int line = 1, col = 1;
    for (qsizetype i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            col = 1;
        } else {
            ++col;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

// A number literal as a message shows it: whole up to 40 characters, else its start
// and its length, so a message stays one readable line whatever the document holds.
std::string excerpt(const char* s, std::size_t n) {
    if (n <= 40) return std::string(s, n);
    return std::string(s, 32) + "… (" + std::to_string(n) + " characters)";
}

// Builds QJsonValues from RapidJSON's SAX events. Numbers arrive as their text
// (kParseNumbersAsStringsFlag) and are converted by std::from_chars, which rounds
// correctly. A handler that returns false stops the parse; `failure` then says why.
class Builder : public rapidjson::BaseReaderHandler<rapidjson::UTF8<>, Builder> {
  public:
    Builder(const QByteArray& text, const rapidjson::MemoryStream& stream)
        : text_(text), stream_(stream) {}

    bool Null() { return add(QJsonValue(QJsonValue::Null)); }
    bool Bool(bool b) { return add(QJsonValue(b)); }
    bool RawNumber(const char* s, rapidjson::SizeType n, bool) {
        double v = 0.0;
        const auto [end, ec] = std::from_chars(s, s + n, v);
        if (ec != std::errc() || end != s + n || !std::isfinite(v)) {
            failure = "the number " + excerpt(s, n) + " is not a finite double (at " +
                      position(text_, static_cast<qsizetype>(stream_.Tell())) + ")";
            return false;
        }
        return add(QJsonValue(v));
    }
    bool String(const char* s, rapidjson::SizeType n, bool) {
        return add(QJsonValue(QString::fromUtf8(s, n)));
    }
    bool StartObject() { return open(true); }
    bool Key(const char* s, rapidjson::SizeType n, bool) {
        Frame& f = stack_.back();
        f.key = QString::fromUtf8(s, n);
        // The key's position: the offset after its closing quote, less its length.
        const auto at = static_cast<qsizetype>(stream_.Tell()) - static_cast<qsizetype>(n) - 2;
        const auto first = f.keyAt.constFind(f.key);
        if (first != f.keyAt.constEnd()) {
            failure = path(f.key.toStdString()) + ": duplicate key at " + position(text_, at) +
                      " (first at " + *first + ")";
            return false;
        }
        f.keyAt.insert(f.key, position(text_, at));
        return true;
    }
    bool EndObject(rapidjson::SizeType) { return close(); }
    bool StartArray() { return open(false); }
    bool EndArray(rapidjson::SizeType) { return close(); }

    QJsonValue root;
    std::string failure;

  private:
    struct Frame {
        bool isObject = true;
        QJsonObject object;
        QJsonArray array;
        QString key;                        // the key whose value comes next
        QHash<QString, std::string> keyAt;  // where each key of this object was
    };

    bool open(bool isObject) {
        if (static_cast<int>(stack_.size()) >= kMaxJsonDepth) {
            failure = "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels (at " +
                      position(text_, static_cast<qsizetype>(stream_.Tell())) + ")";
            return false;
        }
        stack_.push_back(Frame{isObject, {}, {}, {}, {}});
        return true;
    }
    bool close() {
        Frame f = std::move(stack_.back());
        stack_.pop_back();
        return add(f.isObject ? QJsonValue(f.object) : QJsonValue(f.array));
    }
    bool add(QJsonValue v) {
        if (stack_.empty()) {
            root = std::move(v);
        } else if (Frame& f = stack_.back(); f.isObject) {
            f.object.insert(f.key, std::move(v));
        } else {
            f.array.append(std::move(v));
        }
        return true;
    }
    // "loop.duration": the keys of the enclosing objects, then `key`.
    std::string path(const std::string& key) const {
        std::string out;
        for (const Frame& f : stack_) {
            if (&f == &stack_.back()) break;
            if (f.isObject) {
                out += shownKey(f.key) + '.';
            } else {
                if (!out.empty()) out.pop_back();  // the '.' before an index
                out += '[' + std::to_string(f.array.size()) + "].";
            }
        }
        out += shownKey(QString::fromStdString(key));
        // A deep path keeps its end, the part that names what is duplicated.
        constexpr std::size_t kLongestPath = 160;
        if (out.size() > kLongestPath) {
            std::size_t from = out.size() - kLongestPath;
            while (from < out.size() && (static_cast<unsigned char>(out[from]) & 0xC0) == 0x80)
                ++from;  // not inside a UTF-8 sequence
            out = "…" + out.substr(from);
        }
        return out;
    }

    const QByteArray& text_;
    const rapidjson::MemoryStream& stream_;
    std::vector<Frame> stack_;
};

}  // namespace

QJsonValue parseStrictJson(const QByteArray& text) {
    // RapidJSON takes a NUL byte for the end of the input, so it is refused here.
    if (const qsizetype nul = text.indexOf('\0'); nul >= 0)
        throw JsonSyntaxError("not valid JSON at " + position(text, nul) + ": a NUL byte");
    rapidjson::MemoryStream stream(text.constData(), static_cast<std::size_t>(text.size()));
    Builder builder(text, stream);
    rapidjson::Reader reader;
    constexpr unsigned kFlags = rapidjson::kParseValidateEncodingFlag |
                                rapidjson::kParseIterativeFlag |
                                rapidjson::kParseNumbersAsStringsFlag;
    const rapidjson::ParseResult ok = reader.Parse<kFlags>(stream, builder);
    if (!builder.failure.empty()) throw JsonSyntaxError(builder.failure);
    if (!ok) {
        const auto at = static_cast<qsizetype>(ok.Offset());
        std::string why = rapidjson::GetParseError_En(ok.Code());
        // RapidJSON calls a raw control character in a string an invalid escape.
        if (ok.Code() == rapidjson::kParseErrorStringEscapeInvalid && at < text.size() &&
            static_cast<unsigned char>(text[at]) < 0x20) {
            char code[8];
            std::snprintf(code, sizeof code, "U+%04X", static_cast<unsigned char>(text[at]));
            why = std::string("a raw control character (") + code +
                  ") in a string; write it escaped (\\n, \\t, \\u0000)";
        }
        throw JsonSyntaxError("not valid JSON at " + position(text, at) + ": " + why);
    }
    return builder.root;
}

}  // namespace sa::io
