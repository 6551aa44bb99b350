// `slidingarm sweep --merge DIR... --out OUT`: the shards of one sweep, joined into the
// sweep.csv that one process would have written (rows in run order).
#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "cli/CommandLine.h"
#include "cli/ExitCodes.h"
#include "cli/SweepFiles.h"
#include "io/StagedFiles.h"

namespace sa::cli {

bool readWholeFile(const QString& path, QByteArray& out, QString* error) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        *error = path + QStringLiteral(": ") + f.errorString();
        return false;
    }
    out = f.readAll();
    return true;
}

// value(), not operator[]: on a non-const object that would insert the missing keys.
bool samePlan(const QJsonObject& a, const QJsonObject& b) {
    for (const char* key : {"grid", "monteCarlo", "scenario", "controllers", "runs"})
        if (a.value(key) != b.value(key)) return false;
    return true;
}

int sweepMerge(const QCommandLineParser& p) {
    const QStringList dirs = p.positionalArguments();
    if (dirs.isEmpty() || !p.isSet(QStringLiteral("out"))) {
        printError(QStringLiteral("sweep --merge: expects shard folders and --out DIR"));
        return kExitBadInput;
    }
    QByteArray header;
    QJsonObject summary;
    double wall = 0;
    std::vector<std::pair<unsigned long long, QByteArray>> rows;
    std::map<unsigned long long, QString> from;
    QString error;
    for (const QString& d : dirs) {
        QByteArray csv, json;
        if (!readWholeFile(QDir(d).filePath("sweep.csv"), csv, &error) ||
            !readWholeFile(QDir(d).filePath("sweep.json"), json, &error)) {
            printError(error);
            return kExitBadInput;
        }
        const QJsonObject meta = QJsonDocument::fromJson(json).object();
        const qsizetype eol = csv.indexOf('\n');
        const QByteArray head = csv.left(eol + 1);
        if (summary.isEmpty()) {
            header = head;
            summary = meta;
        } else if (head != header || !samePlan(meta, summary)) {
            printError(QStringLiteral("%1: not a shard of the same sweep as %2 (its plan, "
                                      "scenario or columns differ)")
                           .arg(d, dirs.front()));
            return kExitBadInput;
        }
        wall += meta["wallSeconds"].toDouble();
        for (qsizetype at = eol + 1; at < csv.size();) {
            qsizetype end = csv.indexOf('\n', at);
            if (end < 0) end = csv.size() - 1;
            const QByteArray line = csv.mid(at, end - at + 1);
            at = end + 1;
            bool ok = false;
            const unsigned long long run = line.left(line.indexOf(',')).toULongLong(&ok);
            if (!ok) {
                printError(QStringLiteral("%1/sweep.csv: a row without a run number").arg(d));
                return kExitBadInput;
            }
            const auto [it, fresh] = from.emplace(run, d);
            if (!fresh && it->second != d) {
                printError(
                    QStringLiteral("run %1 is in both %2 and %3").arg(run).arg(it->second, d));
                return kExitBadInput;
            }
            rows.emplace_back(run, line);
        }
    }
    const auto runs = static_cast<unsigned long long>(summary.value("runs").toDouble());
    if (from.size() != runs) {
        printError(QStringLiteral("the shards hold %1 of the sweep's %2 runs; merge all of them")
                       .arg(from.size())
                       .arg(runs));
        return kExitBadInput;
    }
    // Stable: the two rows (joints 1 and 2) of a run keep their order.
    std::stable_sort(rows.begin(), rows.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    QByteArray out = header;
    for (const auto& r : rows) out += r.second;
    summary["runsDone"] = static_cast<double>(runs);
    summary["firstRun"] = 0;
    summary["endRun"] = static_cast<double>(runs);
    summary["wallSeconds"] = wall;
    QJsonArray sources;
    for (const QString& d : dirs) sources.append(d);
    summary["mergedFrom"] = sources;
    const QString dir = p.value(QStringLiteral("out"));
    io::StagedFiles files;
    if (!files.stage(QDir(dir).filePath("sweep.csv"), out, &error) ||
        !files.stage(QDir(dir).filePath("sweep.json"), QJsonDocument(summary).toJson(), &error) ||
        !files.commit(&error)) {
        printError(error);
        return kExitFailure;
    }
    std::printf("merged %llu runs from %lld shards into %s\n", runs,
                static_cast<long long>(dirs.size()), qPrintable(QDir(dir).filePath("sweep.csv")));
    return kExitOk;
}

}  // namespace sa::cli
