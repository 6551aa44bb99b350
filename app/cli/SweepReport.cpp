#include "cli/SweepReport.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <map>
#include <string>

#include "cli/CommandLine.h"
#include "cli/SweepFiles.h"
#include "io/StagedFiles.h"
#include "io/SweepCsv.h"
#include "math/ClopperPearson.h"
#include "params/Number.h"
#include "plot/SweepFigures.h"
#include "run/ExitCodes.h"

namespace sa::cli {

namespace {

std::string number(double v) {
    std::string s;
    appendNumber(s, v, NumberForm::Shortest);
    return s;
}

// spec.csv and spec.md: one row per controller.
void specTables(const Spec& spec, const std::map<ControllerKind, SpecCount>& tally,
                std::string& csv, std::string& md) {
    csv = "controller,runs,met,fraction,lower95,upper95,refused,diverged\n";
    md = "Runs meeting `" + spec.text() +
         "` (both joints; a diverged run does not; refused points are not runs), with the "
         "95 % Clopper-Pearson interval:\n\n"
         "| controller | runs | met | fraction | 95 % interval | refused | diverged |\n"
         "|---|---:|---:|---:|---|---:|---:|\n";
    for (const auto& [k, t] : tally) {
        const std::string name(toString(k));
        std::string f, lo, hi;
        char fraction[32] = "–", interval[64] = "–";
        if (t.runs > 0) {
            const ProportionInterval p = clopperPearson(t.met, t.runs);
            f = number(p.estimate);
            lo = number(p.lower);
            hi = number(p.upper);
            std::snprintf(fraction, sizeof fraction, "%.3f", p.estimate);
            std::snprintf(interval, sizeof interval, "[%.3f, %.3f]", p.lower, p.upper);
        }
        csv += name + ',' + std::to_string(t.runs) + ',' + std::to_string(t.met) + ',' + f + ',' +
               lo + ',' + hi + ',' + std::to_string(t.refused) + ',' + std::to_string(t.diverged) +
               '\n';
        md += "| " + name + " | " + std::to_string(t.runs) + " | " + std::to_string(t.met) + " | " +
              fraction + " | " + interval + " | " + std::to_string(t.refused) + " | " +
              std::to_string(t.diverged) + " |\n";
    }
}

}  // namespace

int sweepReport(const QString& dir, const std::optional<Spec>& spec, const QString& plotsDir) {
    const QString path = QDir(dir).filePath(QStringLiteral("sweep.csv"));
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        printError(path + QStringLiteral(": ") + file.errorString());
        return kExitBadInput;
    }
    io::SweepCsvReader reader;
    QString error;
    if (!reader.start(file, &error)) {
        printError(path + QStringLiteral(": ") + error);
        return kExitBadInput;
    }
    // The grid's count per axis (none for Monte Carlo draws), from sweep.json.
    QByteArray meta;
    if (!readWholeFile(QDir(dir).filePath(QStringLiteral("sweep.json")), meta, &error)) {
        printError(error);
        return kExitBadInput;
    }
    std::vector<std::size_t> counts;
    for (const QJsonValue& axis : QJsonDocument::fromJson(meta).object().value("grid").toArray())
        counts.push_back(static_cast<std::size_t>(axis.toObject().value("count").toDouble()));
    ui::SweepFigures figures(reader.variedPaths(), counts);
    std::map<ControllerKind, SpecCount> tally;
    io::SweepRow row, first;
    bool havePair = false;
    while (reader.next(row, &error)) {
        figures.add(row);
        if (!spec) continue;
        if (row.joint == 1) {
            first = row;
            havePair = true;
            continue;
        }
        if (!havePair || first.run != row.run) {
            printError(path + QStringLiteral(": run %1 lacks its joint 1 row").arg(row.run));
            return kExitBadInput;
        }
        havePair = false;
        tally[row.controller].add(*spec, row.runStatus, {first.metrics, row.metrics});
    }
    if (!error.isEmpty()) {
        printError(path + QStringLiteral(": ") + error);
        return kExitBadInput;
    }
    if (spec) {
        std::string csv, md;
        specTables(*spec, tally, csv, md);
        io::StagedFiles files;
        if (!files.stage(QDir(dir).filePath("spec.csv"), QByteArray::fromStdString(csv), &error) ||
            !files.stage(QDir(dir).filePath("spec.md"), QByteArray::fromStdString(md), &error) ||
            !files.commit(&error)) {
            printError(error);
            return kExitFailure;
        }
        std::fputs(md.c_str(), stdout);
        std::printf("wrote %s and spec.md\n", qPrintable(QDir(dir).filePath("spec.csv")));
    }
    if (!plotsDir.isEmpty()) {
        if (!figures.write(plotsDir, spec ? spec->text() : std::string(), tally, &error)) {
            printError(QStringLiteral("--plots: ") + error);
            return kExitFailure;
        }
        std::printf("wrote the figures into %s\n", qPrintable(plotsDir));
    }
    return kExitOk;
}

}  // namespace sa::cli
