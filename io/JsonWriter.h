#pragma once
/// @file JsonWriter.h
/// A small streaming JSON writer that keeps keys in the order they are written,
/// so a saved scenario reads in the order of the parameter tables (QJsonObject
/// would sort them alphabetically).

#include <QByteArray>

#include <string>
#include <string_view>
#include <vector>

namespace sa::io {

/// Writes indented JSON; the caller pairs begin/end calls. Non-finite numbers become null.
class JsonWriter {
  public:
    void beginObject();
    void endObject();
    void beginArray();
    void endArray();
    /// The key of the next value inside an object.
    void key(std::string_view k);
    void value(double v);
    void value(bool v);
    void value(int v) { value(static_cast<double>(v)); }
    void value(long v) { value(static_cast<double>(v)); }
    void value(std::string_view s);
    void value(const char* s) { value(std::string_view(s)); }
    void null();

    /// The document so far, with a final newline.
    [[nodiscard]] QByteArray bytes() const;

  private:
    void beforeValue();
    void newline();
    struct Level {
        bool object;
        int count;
    };
    std::vector<Level> stack_;
    std::string out_;
    bool afterKey_ = false;
};

/// s as a JSON string literal, quotes included.
std::string jsonQuoted(std::string_view s);

}  // namespace sa::io
