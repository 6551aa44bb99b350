#include "cli/SweepFiles.h"

#include <QFile>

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
const char* planDifference(const QJsonObject& a, const QJsonObject& b) {
    for (const char* key : {"grid", "monteCarlo", "scenario", "controllers", "runs"})
        if (a.value(key) != b.value(key)) return key;
    return nullptr;
}

bool readSweepRuns(const QString& path, io::SweepRunRange range,
                   const std::function<void(const io::SweepRunRows&)>& onRun, QString* error) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *error = path + QStringLiteral(": ") + file.errorString();
        return false;
    }
    io::SweepRunReader reader(std::move(range));
    io::SweepRunRows run;
    if (reader.start(file, error)) {
        while (reader.next(run, error)) onRun(run);
        if (error->isEmpty()) return true;
    }
    *error = path + QStringLiteral(": ") + *error;
    return false;
}

void StatusCount::add(const std::string& status) {
    (status == "refused" ? refused : status == "diverged" ? diverged : finished)++;
}

QJsonObject statusJson(const StatusTally& tally) {
    QJsonObject o;
    for (const auto& [k, t] : tally)
        o[QString::fromUtf8(toString(k).data())] =
            QJsonObject{{"finished", static_cast<double>(t.finished)},
                        {"diverged", static_cast<double>(t.diverged)},
                        {"refused", static_cast<double>(t.refused)}};
    return o;
}

}  // namespace sa::cli
