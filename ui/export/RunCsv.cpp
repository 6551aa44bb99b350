#include "export/RunCsv.h"

#include <string>

#include "io/CsvCell.h"
#include "io/ExportRecord.h"
#include "io/StagedFiles.h"
#include "io/StreamedFile.h"
#include "io/TrajectoryCsv.h"
#include "runs/RunList.h"

namespace sa::ui {

namespace {

// Stages the CSV's record beside it and commits both, or neither.
bool commitWithRecord(auto& csv, const QString& path, const QByteArray& record, QString* error) {
    if (record.isEmpty()) return csv.commit(error);
    io::StagedFiles files;
    return csv.stageAs(files, path, error) && files.stage(io::recordPathFor(path), record, error) &&
           files.commit(error);
}

}  // namespace

bool writeRunCsv(std::span<const Sample> samples, const QString& path, QString* error,
                 const QByteArray& record) {
    io::TrajectoryCsvWriter out(path);
    if (!out.open(error)) return false;
    for (const Sample& s : samples) out.add(s);
    return commitWithRecord(out, path, record, error);
}

bool writeRunsCsv(const RunList& runs, const QString& path, QString* error,
                  const QByteArray& record) {
    io::StreamedFile out(path);
    if (!out.open(error)) return false;
    out.append(std::string("run,") + io::trajectoryCsvHeader() + "\n");
    std::string row;
    for (const RunView& r : runs.runs()) {
        std::string name;
        io::appendCsvCell(name, r.name.toStdString());
        for (const Sample& s : r.history.samples()) {
            row = name + ',';
            io::appendCsvRow(row, s);
            out.append(row);
        }
    }
    return commitWithRecord(out, path, record, error);
}

}  // namespace sa::ui
