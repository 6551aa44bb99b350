#include "io/OptionText.h"

#include <QStringConverter>
#include <QStringList>

#include <cstdio>
#include <string_view>

#include "io/JsonWriter.h"

namespace sa::io {

std::string shownValue(const QString& value) {
    bool plain = !value.isEmpty() && value.trimmed() == value;
    for (const QChar c : value) plain = plain && c.isPrint() && c != u'"';
    return plain ? value.toStdString() : jsonQuoted(value.toStdString());
}

std::string shownKey(const QString& key) {
    constexpr qsizetype kLongest = 40;
    bool plain = key.size() <= kLongest && !key.isEmpty() && key.trimmed() == key;
    for (const QChar c : key) plain = plain && c.isPrint() && c != u'"';
    if (plain) return key.toStdString();
    std::string out = jsonQuoted(key.left(kLongest).toStdString());
    if (key.size() > kLongest) out += "...";
    return out;
}

QString optionError(const QString& option, const QString& value, const QString& rule) {
    return QStringLiteral("%1 = %2: %3")
        .arg(option, QString::fromStdString(shownValue(value)), rule);
}

QString repeatedOrEmptyOption(const QCommandLineParser& p, const QStringList& repeatable) {
    QStringList seen;
    for (const QString& n : p.optionNames()) {
        const QString option = (n.size() == 1 ? QStringLiteral("-") : QStringLiteral("--")) + n;
        const QStringList values = p.values(n);
        if (seen.contains(n) && !repeatable.contains(n))
            return optionError(option, values.isEmpty() ? QString() : values.back(),
                               QStringLiteral("given more than once"));
        seen << n;
        for (const QString& v : values)
            if (v.trimmed().isEmpty())
                return optionError(option, v, QStringLiteral("must not be empty"));
    }
    return {};
}

std::string nonUtf8Argument(int argc, const char* const* argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg(argv[i]);
        QStringDecoder utf8(QStringConverter::Utf8, QStringConverter::Flag::Stateless);
        // Converting to QString is what decodes (decode() alone is lazy).
        [[maybe_unused]] const QString decoded =
            utf8.decode(QByteArrayView(arg.data(), qsizetype(arg.size())));
        if (!utf8.hasError()) continue;
        std::string shown = "\"";  // the bytes as C escapes, so the message stays text
        for (const char c : arg) {
            const auto u = static_cast<unsigned char>(c);
            if (u >= 0x20 && u < 0x7f && c != '"' && c != '\\') {
                shown += c;
            } else {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\x%02x", u);
                shown += buf;
            }
        }
        shown += '"';
        return "argument " + std::to_string(i) + " = " + shown +
               ": is not UTF-8; file names and options are read as UTF-8 (rename the file)";
    }
    return {};
}

}  // namespace sa::io
