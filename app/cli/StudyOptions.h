#pragma once
/// @file StudyOptions.h
/// `study`'s own options (docs/study.md), read into StudySettings and a shard's task range
/// and checked before anything runs.

#include <QCommandLineParser>
#include <QString>

#include <cstddef>

#include "run/Sweep.h"
#include "study/Study.h"

namespace sa::cli {

/// --merge and --shard, which decide what the command does.
inline const QString kStudyMerge = QStringLiteral("merge"), kStudyShard = QStringLiteral("shard"),
                     kStudyQuick = QStringLiteral("quick");

/// Adds --seeds, --first-seed, --budget, --objective, --aggregate, --envelope, --validate,
/// --stress, --draw-seed, --evals-per-gain, --converge, --fronts, --level, --quick, --jobs,
/// --shard and --merge to p.
void addStudyOptions(QCommandLineParser& p);

/// The options into s (its defaults already there); false after printing the refusal.
bool readStudySettings(const QCommandLineParser& p, StudySettings& s);

/// --shard K/N as a task range (all `tasks` without it); false after printing the refusal.
bool readStudyShard(const QCommandLineParser& p, std::size_t tasks, RunRange& range);

}  // namespace sa::cli
