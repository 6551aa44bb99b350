#pragma once
/// @file ExportRecord.h
/// What made an exported file: the program's version, the time range, and per run its
/// law, switching function, gains and whole scenario. Written as a JSON file beside a
/// CSV, a clip or the figures (recordPathFor), and into a chart's PNG text chunk or SVG
/// description (docs/window.md).

#include <QByteArray>
#include <QString>

#include <string>
#include <vector>

#include "sim/Scenario.h"

namespace sa::io {

/// One run as an export saw it.
struct RecordedRun {
    std::string name;  ///< the run's name in the window, e.g. "nftsmc-t2"
    Scenario scenario;
    double t0 = 0.0, t1 = 0.0;  ///< the run's first and last sample, s
    long samples = 0;           ///< samples the run held
};

/// An export's provenance.
struct ExportRecord {
    std::string what;                ///< "trajectory", "runs", "charts" or "clip"
    std::string version;             ///< the program's, e.g. "0.9.0"
    std::vector<std::string> files;  ///< the files the export wrote, by name
    double t0 = 0.0, t1 = 0.0;       ///< the time range exported (a chart's x axis), s
    std::vector<RecordedRun> runs;
};

/// The record as indented JSON: {"slidingarm", "what", "files", "timeRange", "runs": [{
/// "name", "controller", "switching", "gains": {the law's sections}, "scenario": {a whole
/// scenario file}, "timeRange", "samples"}]}.
QByteArray exportRecordJson(const ExportRecord& r);

/// Where the record of what an export wrote to `path` goes: beside it, under its whole
/// name with ".json" after it (clip.gif → clip.gif.json, trajectory.csv →
/// trajectory.csv.json), so it never takes the name of another file, the scenario
/// clip.json or the record of clip.webm. Every record file's name comes from here.
QString recordPathFor(const QString& path);

/// The same in one line of text for a caption: "slidingarm 0.9.0, nftsmc-t2 (sat), t 0-10 s".
std::string exportCaption(const ExportRecord& r);

}  // namespace sa::io
