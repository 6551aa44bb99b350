#pragma once
/// @file PyStudy.h
/// A study for Python: the settings read by the rules `slidingarm study` applies, the
/// protocol run by the core's study (core/study), the same rows and verdict.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "study/Study.h"
#include "study/StudySummary.h"

namespace sa::py {

/// What `slidingarm.study` asks for, as the options of `slidingarm study` spell it; an
/// empty or zero field keeps the study's default.
struct StudyRequest {
    std::vector<std::string> controllers;  ///< empty: every built-in law
    bool quick = false;
    std::size_t seeds = 0;
    std::uint64_t firstSeed = 1;
    std::string budget, objective, aggregate, envelope;
    long validate = -1, stress = -1;
    std::size_t evaluationsPerGain = 0;
    std::vector<double> fronts;
    bool noFronts = false;
    double level = 0.0;
    std::uint64_t drawSeed = 1;
    std::size_t jobs = 0;
};

/// A study's outcome: its rows, summary and verdict.
struct StudyOutcome {
    StudySettings settings;
    StudyRecords records;
    StudySummary summary;
    std::vector<std::string> verdict;
};

/// The settings of q for base; throws std::invalid_argument naming the option.
StudySettings studySettings(const Scenario& base, const StudyRequest& q);

/// Runs the whole study of base; throws std::invalid_argument when it may not run.
StudyOutcome runStudy(const Scenario& base, const StudyRequest& q);

}  // namespace sa::py
