#pragma once
/// @file TuneOutput.h
/// Where `slidingarm tune` writes its result, checked before the search and written as
/// one commit after it (docs/cli.md). A finished tune: DIR/fair-table.md and .csv,
/// tuning.csv, convergence.csv and .svg, tune.json and tuned/NAME.json. An interrupted
/// one only when asked (--keep-partial), under names marked partial (fair-table.partial.md,
/// ..., tune.partial.json, tuned.partial/NAME.json): it neither replaces a finished result
/// nor passes for one. tune.json lists its result's files, so the next result of the same
/// kind removes, in its own commit, the tuned files of the last one it does not write.

#include <QString>
#include <QStringList>

#include <vector>

#include "cli/TuneFiles.h"

namespace sa::cli {

class CommandOutputs;

class TuneOutput {
  public:
    /// Writes through out: its folder, its partial names and its staged files.
    TuneOutput(CommandOutputs& out, std::vector<ControllerKind> kinds);

    /// Before the search: DIR made if missing and writable, tuned/ (and tuned.partial/
    /// when a partial result may be kept) a writable folder where it exists, and no
    /// folder where one of the files goes. False and *error naming the path.
    bool prepare(QString* error);
    /// Writes laws as one result, partial when the work was interrupted; *written gets
    /// the names written, relative to DIR, tuned files first. False and *error when a
    /// file cannot be written, the previous result then left as it was.
    bool write(const std::vector<TunedLaw>& laws, const TuneRun& run, double seconds,
               QStringList* written, QString* error);

  private:
    /// prepare()'s checks once DIR is there.
    bool check(QString* error) const;
    /// The tuned files the result of that kind now in DIR lists (from its tune.json).
    [[nodiscard]] QStringList tunedFilesListed(bool partial) const;

    CommandOutputs& out_;
    std::vector<ControllerKind> kinds_;
};

}  // namespace sa::cli
