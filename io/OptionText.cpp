#include "io/OptionText.h"

#include <QStringList>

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

}  // namespace sa::io
