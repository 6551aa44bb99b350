#include "run/Sweep.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "params/Number.h"
#include "run/ParallelRunner.h"
#include "sim/FieldValue.h"

namespace sa {

namespace {

// SplitMix64 (Steele, Lea, Flood 2014): a counter-based generator, so the draws of a
// point follow from (seed, point) without generating the points before it.
std::uint64_t splitMix(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// Uniform in [0, 1) with 53 random bits.
double unit(std::uint64_t& state) {
    return static_cast<double>(splitMix(state) >> 11) * 0x1.0p-53;
}

}  // namespace

std::optional<std::string> SweepAxis::refusal() const {
    if (count < 1) return "N must be a whole number of at least 1";
    for (const double v : {from, to})
        if (!field.info.range.contains(v))
            return field.path + " = " + number(v) + " lies outside the field's range " +
                   field.info.range.describe();
    if (!field.info.integer) return std::nullopt;
    // A whole-number field: every value of the grid, not only its ends, must be whole.
    if (count > 1 && std::abs(to - from) + 1 < static_cast<double>(count))
        return field.path + " is a whole number: " + std::to_string(count) + " values from " +
               number(from) + " to " + number(to) + " would hold fractions";
    for (std::size_t i = 0; i < count; ++i) try {
            checkFieldValue(field, value(i));
        } catch (const ValidationError& e) {
            return std::string(e.what());
        }
    return std::nullopt;
}

double SweepAxis::value(std::size_t i) const {
    if (count <= 1) return from;
    if (i + 1 == count) return to;  // exactly TO, whatever the rounding of the steps
    return from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1);
}

std::size_t SweepPlan::pointCount() const {
    if (draws > 0) return draws;
    if (grid.empty()) return 1;
    std::size_t n = 1;
    for (const SweepAxis& a : grid) n *= a.count;
    return n;
}

std::vector<std::string> SweepPlan::variedPaths() const {
    std::vector<std::string> paths;
    if (draws > 0)
        for (const SweepSpread& s : spreads) paths.push_back(s.field.path);
    else
        for (const SweepAxis& a : grid) paths.push_back(a.field.path);
    return paths;
}

std::vector<double> SweepPlan::values(std::size_t point) const {
    std::vector<double> v;
    if (draws > 0) {
        std::uint64_t state = seed;
        splitMix(state);
        state ^= point * 0xD1B54A32D192ED03ull;  // a stream per point
        for (const SweepSpread& s : spreads) {
            const double base = s.field.get(this->base);
            v.push_back(base + s.halfWidth * (2.0 * unit(state) - 1.0));
        }
        return v;
    }
    v.resize(grid.size());
    for (std::size_t k = grid.size(); k-- > 0;) {  // last axis fastest
        v[k] = grid[k].value(point % grid[k].count);
        point /= grid[k].count;
    }
    return v;
}

Scenario SweepPlan::scenarioWith(const std::vector<double>& v, ControllerKind k) const {
    Scenario s = base;
    s.control.controller.kind = k;
    bool seedVaried = false;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const ScenarioField& f = draws > 0 ? spreads[i].field : grid[i].field;
        f.set(s, f.info.integer ? std::round(v[i]) : v[i]);
        seedVaried = seedVaried || f.path == "sensor.seed" || f.path == "disturbance.seed";
    }
    if (!seedVaried) {
        // Each point its own noise, the same for every controller at the point (common
        // random numbers): the seeds mixed with the point's varied values (docs/model.md §10).
        std::uint64_t h = 0x6A09E667F3BCC909ull;
        for (const double x : v) {
            std::uint64_t state = h ^ std::bit_cast<std::uint64_t>(x);
            h = splitMix(state);
        }
        const auto mixed = [&](int seed) {
            std::uint64_t state = h ^ static_cast<std::uint64_t>(seed);
            return static_cast<int>(1 + splitMix(state) % 0x7FFFFFFEull);  // in [1, 2³¹ − 1]
        };
        if (!v.empty()) {
            s.sensor.seed = mixed(s.sensor.seed);
            s.disturbance.seed = mixed(s.disturbance.seed);
        }
    }
    return s;
}

std::size_t runSweep(const SweepPlan& plan, std::size_t begin, std::size_t end, std::size_t jobs,
                     const StopToken& stop,
                     const std::function<void(std::span<const SweepRun>)>& onChunk,
                     std::size_t chunk) {
    std::vector<SweepRun> runs;
    std::size_t done = begin;
    while (done < end) {
        const std::size_t n = std::min(chunk, end - done);
        runs.assign(n, SweepRun{});
        forEachParallel(n, jobs, [&](std::size_t i) {
            SweepRun& r = runs[i];
            r.run = done + i;
            r.point = r.run / plan.controllers.size();
            r.controller = plan.controllers[r.run % plan.controllers.size()];
            r.values = plan.values(r.point);
            const Scenario s = plan.scenarioWith(r.values, r.controller);  // values drawn once
            try {
                validate(s);
            } catch (const ValidationError& e) {
                r.refusal = e.what();
                return;
            }
            if (stop.requested()) return;
            r.result = simulate(s, {}, stop);
            r.result.scenario = Scenario{};
        });
        if (stop.requested()) {
            // Only whole chunks count: the runs of this one may be cut.
            return done - begin;
        }
        onChunk(runs);
        done += n;
    }
    return done - begin;
}

RunRange shardRange(std::size_t runs, std::size_t k, std::size_t n) {
    const auto at = [&](std::size_t i) {
        return runs / n * i + runs % n * i / n;  // floor(runs · i / n) without overflow
    };
    return {at(k - 1), at(k)};
}

}  // namespace sa
