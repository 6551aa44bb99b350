#pragma once
// For every numeric field of every section of the scenario tables: a value just
// below and just above its range (where the range has a finite end), written as a
// one-field scenario file. Open ends: the end itself is outside; closed ends: one
// unit beyond. Shared by the reader's, the command line's and the window's tests.
#include <QByteArray>
#include <QString>

#include <algorithm>
#include <cmath>
#include <string_view>
#include <type_traits>
#include <vector>

#include "params/Number.h"
#include "sim/Scenario.h"

struct OutOfRangeCase {
    QByteArray json;
    QString field;  // "section.name"
    QString rule;   // a part of the message
};

inline std::vector<OutOfRangeCase> outOfRangeCases() {
    std::vector<OutOfRangeCase> cases;
    sa::Scenario s;
    sa::forEachSection(s, [&](std::string_view section, auto& sec) {
        using T = std::remove_cvref_t<decltype(sec)>;
        for (const auto& f : T::fields()) {
            if (f.isFlag()) continue;
            const sa::Range r = f.info.range;
            const QString full = QString::fromUtf8(section.data(), qsizetype(section.size())) +
                                 '.' + QString::fromUtf8(f.info.name.data(), f.info.name.size());
            auto add = [&](double v) {
                if (!std::isfinite(v)) return;
                const QByteArray json =
                    "{\"" + QByteArray(section.data(), section.size()) + "\": {\"" +
                    QByteArray(f.info.name.data(), f.info.name.size()) +
                    "\": " + QByteArray::fromStdString(sa::number(v, sa::NumberForm::Shortest)) +
                    "}}";
                cases.push_back({json, full, QStringLiteral("must lie in ")});
            };
            add(r.minOpen ? r.min : r.min - std::max(1.0, std::abs(r.min)));
            add(r.maxOpen ? r.max : r.max + std::max(1.0, std::abs(r.max)));
        }
    });
    return cases;
}
