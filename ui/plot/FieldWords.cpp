#include "plot/FieldWords.h"

#include <QStringList>
#include <string>

#include "sim/FieldPath.h"
#include "tune/ScenarioSet.h"

namespace sa::ui {

namespace {

QString str(std::string_view v) {
    return QString::fromUtf8(v.data(), qsizetype(v.size()));
}

}  // namespace

QString fieldWords(std::string_view path) {
    const auto f = findScenarioField(path);
    if (!f) return str(path);
    QStringList words;
    if (!f->info.symbol.empty()) words << str(f->info.symbol);
    words << (f->info.label.empty() ? str(f->info.name) : str(f->info.label));
    if (!f->info.unit.empty()) words << "[" + str(f->info.unit) + "]";
    return words.join(' ');
}

QString scenarioSetWords(std::string_view text) {
    std::string error;
    const auto points = parseScenarioSet(text, &error);
    if (!points) return {};
    QStringList groups;
    for (const QString& group : str(text).split('+')) {
        QStringList factors;
        for (const QString& factor : group.split(';')) {
            const QString field = factor.section('=', 0, 0).trimmed();
            QStringList values;
            for (const QString& v : factor.section('=', 1).split(','))
                values << v.trimmed().replace('-', QChar(0x2212));
            factors << fieldWords(field.toStdString()) + " = " + values.join(", ");
        }
        groups << factors.join(QStringLiteral(" × "));
    }
    const auto n = qsizetype(points->size());
    return (n == 1 ? QStringLiteral("1 scenario: ") : QStringLiteral("%1 scenarios: ").arg(n)) +
           groups.join(QStringLiteral(", then "));
}

}  // namespace sa::ui
