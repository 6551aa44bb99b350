#pragma once
/// @file Study.h
/// The study's protocol (docs/study.md): every law searched under one budget over the
/// training envelope at several seeds, each result run on scenarios the search never saw
/// (inside the envelope and outside it), and searched again under tighter and looser
/// chattering limits for its front. The work is a list of tasks, one search each, that
/// depend on nothing but the plan: a shard runs a contiguous part of them.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "run/StopToken.h"
#include "study/StudyRecords.h"
#include "study/StudySettings.h"

namespace sa {

/// The scenarios of a study, made once from its base scenario and settings.
struct StudySets {
    std::vector<SetPoint> trainingPoints, validationPoints, stressPoints;
    std::vector<Scenario> training, validation, stress;
};

/// The sets of base under s: the envelope's corners and centre, drawInside() and
/// drawOutside() (each drawn scenario with its own noise seeds when base has noise);
/// nullopt and *error when a scenario is refused ("training LABEL is refused: why"), the
/// envelope changes a gain a law's search sets, or the objective needs a steady window a
/// scenario does not reach.
std::optional<StudySets> makeStudySets(const Scenario& base, const StudySettings& s,
                                       std::string* error);

/// One search: law `law` at `seed` under the budget, its chattering limit replaced by
/// `chatteringLimit` unless NaN.
struct StudyTask {
    SearchKind kind = SearchKind::Seed;
    ControllerKind law{};
    std::uint64_t seed = 0;
    double chatteringLimit = 0.0;
};

/// Every task of a study in order: for each law its seeds, then for each law its fronts'
/// limits other than the budget's own (whose point is the first seed's search).
[[nodiscard]] std::vector<StudyTask> studyTasks(const StudySettings& s);

/// Called when a task has finished, with the number finished so far.
using StudyProgress = std::function<void(std::size_t finished, const SearchRecord& last)>;

/// Runs tasks [first, end) of the plan on s.jobs threads (one task per thread, each task's
/// runs on its thread, so the rows do not depend on the number of threads) and returns
/// their rows in task order. Stops at the next step of every run once `stop` is
/// requested; the rows of the tasks finished before are returned, the others are not
/// (`complete` false then).
struct StudyPart {
    StudyRecords records;
    bool complete = true;
};
[[nodiscard]] StudyPart runStudyTasks(const StudySets& sets, const StudySettings& s,
                                      std::size_t first, std::size_t end,
                                      const StudyProgress& progress, const StopToken& stop);

}  // namespace sa
