#include "sim/Metrics.h"

#include <algorithm>
#include <cmath>

namespace sa {

std::span<const MetricInfo> metricTable() {
    using J = JointMetrics;
    using O = std::optional<double>;
    static const std::array<MetricInfo, kMetricCount> table{{
        {"rmsError", "RMS error", "rad", false, false, [](const J& m) -> O { return m.rmsError; },
         [](J& m, double v) { m.rmsError = v; }},
        {"maxErrorAfter", "max |e| after the transient", "rad", true, false,
         [](const J& m) { return m.maxErrorAfter; }, [](J& m, double v) { m.maxErrorAfter = v; }},
        {"settlingTime", "settling time", "s", true, false,
         [](const J& m) { return m.settlingTime; }, [](J& m, double v) { m.settlingTime = v; }},
        {"torqueEnergy", "torque energy", "N²m²s", false, true,
         [](const J& m) -> O { return m.torqueEnergy; },
         [](J& m, double v) { m.torqueEnergy = v; }},
        {"chattering", "chattering", "N·m/s", false, true,
         [](const J& m) -> O { return m.chattering; }, [](J& m, double v) { m.chattering = v; }},
        {"maxTorque", "max |τ|", "N·m", false, true, [](const J& m) -> O { return m.maxTorque; },
         [](J& m, double v) { m.maxTorque = v; }},
        {"steadyRms", "steady RMS error", "rad", true, false,
         [](const J& m) { return m.steadyRms; }, [](J& m, double v) { m.steadyRms = v; }},
        {"iae", "IAE", "rad·s", false, false, [](const J& m) -> O { return m.iae; },
         [](J& m, double v) { m.iae = v; }},
    }};
    return table;
}

const MetricInfo* findMetric(std::string_view name) {
    if (name == "rms") name = "rmsError";
    for (const MetricInfo& m : metricTable())
        if (m.name == name) return &m;
    return nullptr;
}

Metrics::Metrics(double settleWindow, double tolerance) : window_(settleWindow), tol_(tolerance) {}

void Metrics::reset() {
    *this = Metrics(window_, tol_);
}

void Metrics::add(const Sample& s, double dt) {
    ++n_;
    if (s.t >= window_) ++steadyN_;
    duration_ += dt;
    for (std::size_t j = 0; j < 2; ++j) {
        const double e = std::abs(s.e[j]);
        const double tau = s.tauApplied[j];  // what reached the arm
        sumE2_[j] += e * e;
        sumAbsE_[j] += e * dt;
        sumTAbsE_[j] += s.t * e * dt;
        if (s.t >= window_) {
            maxAfter_[j] = std::max(maxAfter_[j], e);
            steadyE2_[j] += e * e;
            windowReached_ = true;
        }
        if (e > tol_) lastOut_[j] = s.t;
        // The torque is held for dt (zero-order hold), so ∫τ² dt is exact for it.
        energy_[j] += tau * tau * dt;
        if (havePrev_) tv_[j] += std::abs(tau - prevTau_[j]);
        maxTau_[j] = std::max(maxTau_[j], std::abs(tau));
        prevTau_[j] = tau;
    }
    havePrev_ = true;
}

std::array<JointMetrics, 2> Metrics::joints() const {
    std::array<JointMetrics, 2> out{};
    if (n_ == 0) return out;  // nothing measured: no late error, no settling time
    for (std::size_t j = 0; j < 2; ++j) {
        out[j].rmsError = std::sqrt(sumE2_[j] / static_cast<double>(n_));  // Table I's "MSTE"
        if (windowReached_) {
            out[j].maxErrorAfter = maxAfter_[j];
            out[j].steadyRms = std::sqrt(steadyE2_[j] / static_cast<double>(steadyN_));
        }
        out[j].settlingTime = lastOut_[j];
        out[j].torqueEnergy = energy_[j];
        out[j].chattering = duration_ > 0.0 ? tv_[j] / duration_ : 0.0;
        out[j].maxTorque = maxTau_[j];
        out[j].iae = sumAbsE_[j];
        out[j].itae = sumTAbsE_[j];
    }
    return out;
}

}  // namespace sa
