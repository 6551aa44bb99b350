// `slidingarm sweep --merge DIR... --out OUT`: the shards of one sweep, joined into the
// sweep.csv that one process would have written (rows in run order).
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cli/CommandLine.h"
#include "cli/SweepFiles.h"
#include "io/StagedFiles.h"
#include "io/SweepCsv.h"
#include "run/ExitCodes.h"

namespace sa::cli {

namespace {

// A count of sweep.json: a whole number >= 0 that a double holds exactly.
std::optional<std::size_t> countOf(const QJsonObject& meta, const char* key) {
    const QJsonValue v = meta.value(key);
    const double d = v.toDouble(-1);
    if (!v.isDouble() || d < 0 || d != std::floor(d) || d > 9007199254740992.0) return std::nullopt;
    return static_cast<std::size_t>(d);
}

// The runs a shard's sweep.csv must hold, as its sweep.json says; the reason when that
// is not the sweep.json of a finished shard.
std::optional<io::SweepRunRange> rangeOf(const QJsonObject& meta, QString* why) {
    io::SweepRunRange range;
    for (const QJsonValue& v : meta.value("controllers").toArray()) {
        ControllerKind k{};
        if (!parseController(v.toString().toStdString(), k)) {
            *why = QStringLiteral("an unknown controller in \"controllers\"");
            return std::nullopt;
        }
        range.controllers.push_back(k);
    }
    const QJsonArray axes = meta.contains("monteCarlo")
                                ? meta.value("monteCarlo").toObject().value("spreads").toArray()
                                : meta.value("grid").toArray();
    for (const QJsonValue& a : axes)
        range.variedPaths.push_back(a.toObject().value("field").toString().toStdString());
    const auto first = countOf(meta, "firstRun"), end = countOf(meta, "endRun");
    const auto done = countOf(meta, "runsDone"), runs = countOf(meta, "runs");
    if (range.controllers.empty() || !first || !end || !done || !runs || *first > *end ||
        *end > *runs) {
        *why = QStringLiteral("no controllers, or no run range within the sweep's runs");
        return std::nullopt;
    }
    if (*done != *end - *first) {
        *why = QStringLiteral("%1 of its runs %2 to %3 done; finish the shard first")
                   .arg(*done)
                   .arg(*first)
                   .arg(*end - 1);
        return std::nullopt;
    }
    range.firstRun = *first;
    range.endRun = *end;
    return range;
}

struct Shard {
    QString dir;
    std::size_t first = 0, end = 0;
    QByteArray rows;  // its runs' rows, every one checked
};

}  // namespace

int sweepMerge(const QCommandLineParser& p) {
    const QStringList dirs = p.positionalArguments();
    if (dirs.isEmpty() || !p.isSet(QStringLiteral("out"))) {
        printError(QStringLiteral("sweep --merge: expects shard folders and --out DIR"));
        return kExitBadInput;
    }
    QJsonObject summary;  // the first shard's sweep.json, the merged one's base
    std::vector<std::string> varied;
    std::vector<Shard> shards;
    std::map<QString, QString> listed;  // canonical path -> as given
    StatusTally tally;
    double wall = 0;
    QString error;
    for (const QString& d : dirs) {
        // The same folder twice would hold its runs twice, whatever path names it.
        const QString canonical = QFileInfo(d).canonicalFilePath();
        if (!canonical.isEmpty()) {
            const auto [it, fresh] = listed.emplace(canonical, d);
            if (!fresh) {
                const QString also =
                    it->second == d ? QString() : QStringLiteral(" (also as %1)").arg(it->second);
                printError(QStringLiteral("sweep --merge: %1 is listed twice%2; list each shard "
                                          "once")
                               .arg(d, also));
                return kExitBadInput;
            }
        }
        const QString jsonPath = QDir(d).filePath(QStringLiteral("sweep.json"));
        QByteArray json;
        if (!readWholeFile(jsonPath, json, &error)) {
            printError(error);
            return kExitBadInput;
        }
        const QJsonObject meta = QJsonDocument::fromJson(json).object();
        QString why;
        const auto range = rangeOf(meta, &why);
        if (!range) {
            printError(QStringLiteral("%1: not the sweep.json of a finished shard: %2")
                           .arg(jsonPath, why));
            return kExitBadInput;
        }
        if (summary.isEmpty()) {
            summary = meta;
            varied = range->variedPaths;
            for (const ControllerKind k : range->controllers) tally[k];
        } else if (meta.value("slidingarm") != summary.value("slidingarm")) {
            printError(QStringLiteral("%1: written by slidingarm %2, %3 by slidingarm %4; merge "
                                      "the shards of one version")
                           .arg(d, meta.value("slidingarm").toString(), dirs.front(),
                                summary.value("slidingarm").toString()));
            return kExitBadInput;
        } else if (const char* part = planDifference(meta, summary)) {
            printError(QStringLiteral("%1: not a shard of the same sweep as %2 (its %3 differs)")
                           .arg(d, dirs.front(), QString::fromUtf8(part)));
            return kExitBadInput;
        }
        wall += meta.value("wallSeconds").toDouble();
        Shard shard{d, range->firstRun, range->endRun, {}};
        if (!readSweepRuns(
                QDir(d).filePath(QStringLiteral("sweep.csv")), *range,
                [&](const io::SweepRunRows& run) {
                    shard.rows += run.text;
                    tally[run.joint1.controller].add(run.joint1.status);
                },
                &error)) {
            printError(error);
            return kExitBadInput;
        }
        shards.push_back(std::move(shard));
    }
    // Each shard holds its own range, checked; together they must hold every run once.
    std::stable_sort(shards.begin(), shards.end(),
                     [](const Shard& a, const Shard& b) { return a.first < b.first; });
    const std::size_t runs = *countOf(summary, "runs");
    std::size_t held = 0;
    const Shard* last = nullptr;
    for (const Shard& s : shards) {
        if (s.first == s.end) continue;  // an empty shard (more shards than runs)
        if (last != nullptr && s.first < last->end) {
            printError(
                QStringLiteral("run %1 is in both %2 and %3").arg(s.first).arg(last->dir, s.dir));
            return kExitBadInput;
        }
        held += s.end - s.first;
        last = &s;
    }
    if (held != runs) {
        printError(QStringLiteral("the shards hold %1 of the sweep's %2 runs; merge all of them")
                       .arg(held)
                       .arg(runs));
        return kExitBadInput;
    }
    QByteArray out = QByteArray::fromStdString(io::sweepCsvHeader(varied));
    for (const Shard& s : shards) out += s.rows;
    summary["runsDone"] = static_cast<double>(runs);
    summary["firstRun"] = 0;
    summary["endRun"] = static_cast<double>(runs);
    summary["wallSeconds"] = wall;
    summary["status"] = statusJson(tally);  // from the rows merged: it cannot disagree with them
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
    std::printf("merged %zu runs from %lld shards into %s\n", runs,
                static_cast<long long>(dirs.size()), qPrintable(QDir(dir).filePath("sweep.csv")));
    return kExitOk;
}

}  // namespace sa::cli
