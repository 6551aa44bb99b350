#pragma once
// Helpers of the snapshot tests: scenarios with disturbance and uncertainty on, bitwise
// comparison of recorded runs.

#include <QTest>

#include <cstring>
#include <string>
#include <vector>

#include "control/ControllerRegistry.h"
#include "sim/FieldPath.h"
#include "sim/Simulation.h"

namespace sa::test {

/// The default scenario (10 % uncertainty, the paper's disturbance) on `plant` with `law`.
inline Scenario disturbed(PlantKind plant, ControllerKind law) {
    Scenario s;
    s.plant.kind = plant;
    s.control.controller.kind = law;
    validate(s);
    return s;
}

/// Bitwise equality of two samples: plain doubles, so NaN and −0 count too.
inline bool sameSample(const Sample& a, const Sample& b) {
    return std::memcmp(&a, &b, sizeof(Sample)) == 0;
}

/// The first index where a and b differ (their common length when one is a prefix), or -1.
inline long firstDifference(const std::vector<Sample>& a, const std::vector<Sample>& b) {
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i)
        if (!sameSample(a[i], b[i])) return static_cast<long>(i);
    return a.size() == b.size() ? -1 : static_cast<long>(n);
}

/// Every figure of the metrics equal with ==.
inline bool sameMetrics(const Metrics& a, const Metrics& b) {
    if (a.samples() != b.samples()) return false;
    const auto ja = a.joints(), jb = b.joints();
    for (std::size_t j = 0; j < 2; ++j) {
        const JointMetrics &x = ja[j], &y = jb[j];
        if (x.rmsError != y.rmsError || x.maxErrorAfter != y.maxErrorAfter ||
            x.settlingTime != y.settlingTime || x.torqueEnergy != y.torqueEnergy ||
            x.chattering != y.chattering || x.maxTorque != y.maxTorque)
            return false;
    }
    return true;
}

/// Steps sim until it has taken n steps (or diverged).
inline void runTo(Simulation& sim, long n) {
    while (sim.stepCount() < n && sim.status() != RunStatus::Diverged) sim.step();
}

/// A gain the law reads, as a path: what a branch changes.
inline std::string gainOf(ControllerKind law) {
    const ControllerEntry& e = controllerEntry(law);
    if (e.reads(sectionsOf<&ControlParams::reaching>())) return "reaching.k01";
    if (e.reads(sectionsOf<&ControlParams::ctc>())) return "ctc.kp";
    if (e.reads(sectionsOf<&ControlParams::sta>())) return "sta.L";
    return {};
}

/// s with the field at path multiplied by factor.
inline Scenario scaled(Scenario s, const std::string& path, double factor) {
    const auto f = findScenarioField(path);
    if (f) f->set(s, f->get(s) * factor);
    return s;
}

}  // namespace sa::test
