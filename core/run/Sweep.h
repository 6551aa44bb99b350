#pragma once
/// @file Sweep.h
/// Robustness maps: many runs of one scenario over a grid of field values, or over
/// random draws, for every listed controller. Only metrics are kept, never a
/// trajectory, and results come out in chunks, so memory does not grow with size.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "control/ControllerRegistry.h"
#include "run/Runner.h"
#include "run/StopToken.h"
#include "sim/FieldPath.h"

namespace sa {

/// `FIELD=FROM:TO:N`: N values from FROM to TO, evenly spaced (FROM alone when N = 1).
struct SweepAxis {
    ScenarioField field;
    double from = 0.0, to = 0.0;
    std::size_t count = 1;
    [[nodiscard]] double value(std::size_t i) const;
    /// Why the axis may not run, or nullopt: FROM or TO outside the field's range, N < 1,
    /// or a value a file could not hold (a fraction of a whole-number field). The
    /// command line and the window refuse an axis by this one rule.
    [[nodiscard]] std::optional<std::string> refusal() const;
};

/// `FIELD=±X`: draws uniform in [base − X, base + X] around the scenario's value.
struct SweepSpread {
    ScenarioField field;
    double halfWidth = 0.0;
};

/// What to run. A grid when `grid` is not empty, Monte Carlo when `draws` > 0.
struct SweepPlan {
    Scenario base;
    std::vector<SweepAxis> grid;
    std::size_t draws = 0;
    std::uint64_t seed = 1;
    std::vector<SweepSpread> spreads;
    std::vector<ControllerKind> controllers;

    /// Grid points (the product of the counts, last axis fastest) or draws.
    [[nodiscard]] std::size_t pointCount() const;
    /// Runs: every controller at every point, run r = point r / controllers + controller.
    [[nodiscard]] std::size_t runCount() const { return pointCount() * controllers.size(); }
    /// The varied fields' paths, in the order values() lists them.
    [[nodiscard]] std::vector<std::string> variedPaths() const;
    /// The varied values at a point. A draw depends on the seed and the point's index
    /// alone, so any part of a sweep (a shard, a resumed rest) draws the same values.
    [[nodiscard]] std::vector<double> values(std::size_t point) const;
    /// The base scenario with the varied values v (as values() gives them) and law k. Unless
    /// a seed is among the varied fields, sensor.seed and disturbance.seed are mixed with v:
    /// every point has noise of its own, every controller at a point the same noise.
    [[nodiscard]] Scenario scenarioWith(const std::vector<double>& v, ControllerKind k) const;
};

/// One run's outcome.
struct SweepRun {
    std::size_t run = 0, point = 0;
    ControllerKind controller{};
    std::vector<double> values;
    /// The cross-field rule the point broke ("" when it ran): a result, not an abort.
    std::string refusal;
    RunResult result;  ///< its scenario is cleared: only the metrics are kept
};

/// Runs [begin, end) of the plan on `jobs` threads (0: one per core), handing the
/// results to onChunk in run order, `chunk` runs at a time. Once `stop` is requested the
/// runs stop at their next step and the chunk they were in is dropped: only whole runs
/// are handed on. Returns the number of runs done.
std::size_t runSweep(const SweepPlan& plan, std::size_t begin, std::size_t end, std::size_t jobs,
                     const StopToken& stop,
                     const std::function<void(std::span<const SweepRun>)>& onChunk,
                     std::size_t chunk = 512);

/// The runs [begin, end) of shard k of n (k from 1): contiguous, in order, and the
/// shards together cover every run exactly once.
struct RunRange {
    std::size_t begin = 0, end = 0;
};
[[nodiscard]] RunRange shardRange(std::size_t runs, std::size_t k, std::size_t n);

}  // namespace sa
