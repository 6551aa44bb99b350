#pragma once
/// @file SweepPlanOptions.h
/// `sweep`'s --vary, --monte-carlo/--seed/--spread and --shard, read into a SweepPlan
/// and checked against the parameter tables before anything runs.

#include <QCommandLineParser>
#include <QString>

#include <optional>

#include "run/Sweep.h"

namespace sa::cli {

/// The grid points a sweep may have without --force.
inline constexpr std::size_t kMaxSweepPoints = 1'000'000;

/// Adds --vary, --monte-carlo, --seed, --spread, --shard and --force to p.
void addSweepPlanOptions(QCommandLineParser& p);

/// Fills plan's grid or draws from p (plan.base is already loaded). On a bad value
/// returns the one-line refusal ("--vary = x=1:2:3: unknown field x; ...").
std::optional<QString> readSweepPlan(const QCommandLineParser& p, SweepPlan& plan);

/// --shard K/N as a run range of plan; the whole plan without it. A refusal in *error.
std::optional<RunRange> readShard(const QCommandLineParser& p, const SweepPlan& plan,
                                  QString* error);

}  // namespace sa::cli
