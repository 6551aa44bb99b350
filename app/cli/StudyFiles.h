#pragma once
/// @file StudyFiles.h
/// What `slidingarm study` writes (docs/study.md). A shard: DIR/searches.csv,
/// scenarios.csv and study.json (its plan and its tasks). A whole study, run at once or
/// merged from its shards: those, and report.md, laws.csv, pairs.csv, front.csv,
/// front.svg, front.png, sets.csv and tuned/NAME.json, the same bytes either way.

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <cstddef>
#include <optional>

#include "study/Study.h"
#include "study/StudySummary.h"

namespace sa::cli {

/// A study's inputs as the files name them.
struct StudyInputs {
    QString spec;  ///< the SCENARIO argument
    Scenario base;
    StudySettings settings;
    StudySets sets;
    /// Every input the rows depend on, as one text: two shards merge only when theirs
    /// are equal.
    std::string plan;
    std::size_t tasks = 0;
};

/// The plan text of base under s.
[[nodiscard]] std::string studyPlan(const Scenario& base, const StudySettings& s);

/// study.json: the plan, the tasks this folder holds ([first, end) of `total`; a whole
/// study holds them all) and the files written.
[[nodiscard]] QByteArray studyRecord(const StudyInputs& in, std::size_t first, std::size_t end,
                                     const QStringList& files);

/// A shard folder read back: its rows, checked against the plan (its study.json's plan
/// equal to in.plan, its rows exactly its tasks); nullopt and *error naming the file.
struct ShardRows {
    std::size_t first = 0, end = 0;
    StudyRecords records;
};
std::optional<ShardRows> readShard(const QString& dir, const StudyInputs& in, QString* error);

/// report.md.
[[nodiscard]] QByteArray studyReport(const StudyInputs& in, const StudyRecords& records,
                                     const StudySummary& summary);
/// laws.csv, pairs.csv, front.csv and sets.csv.
[[nodiscard]] QByteArray lawsCsv(const StudySummary& summary);
[[nodiscard]] QByteArray pairsCsv(const StudySummary& summary, const StudySettings& s);
[[nodiscard]] QByteArray frontCsv(const StudySummary& summary);
[[nodiscard]] QByteArray setsCsv(const StudySets& sets);
/// front.svg: every law's front, steady RMS against chattering, both axes logarithmic.
[[nodiscard]] QByteArray frontSvg(const StudySummary& summary, const StudyInputs& in);
/// front.png: the SVG drawn at twice its size; nullopt and *error when it cannot be.
std::optional<QByteArray> frontPng(const QByteArray& svg, QString* error);

}  // namespace sa::cli
