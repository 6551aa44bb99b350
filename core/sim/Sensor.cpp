#include "sim/Sensor.h"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sa {

namespace {
constexpr std::uint64_t kSensorStream = 1;  // the disturbance's noise is stream 2
}

std::string_view toString(VelocitySource v) {
    return kVelocitySourceNames.nameOf(v);
}

bool parseVelocitySource(std::string_view s, VelocitySource& out) {
    return kVelocitySourceNames.parse(s, out);
}

std::span<const Field<SensorParams>> SensorParams::fields() {
    static const std::array<Field<SensorParams>, 5> table{{
        field<&SensorParams::noise>(
            {.name = "noise",
             .symbol = "σ_q",
             .label = "angle noise",
             .unit = "rad",
             .range = {.min = 0.0, .max = 1.0},
             .doc = "standard deviation of Gaussian noise added to each measured angle; 0 = none"}),
        field<&SensorParams::resolution>(
            {.name = "resolution",
             .label = "encoder counts",
             .unit = "counts/rev",
             .range = {.min = 0.0, .max = 1.0e9},
             .doc = "encoder counts per revolution: the measured angle is rounded to the nearest "
                    "multiple of 2π/counts; 0 = not quantized"}),
        field<&SensorParams::delay>(
            {.name = "delay",
             .label = "measurement delay",
             .unit = "periods",
             .range = {.min = 0.0, .max = 1000.0},
             .doc = "whole control periods between a measurement and the control that uses it",
             .needsReset = true}),
        field<&SensorParams::velocityCutoff>(
            {.name = "velocityCutoff",
             .symbol = "f_c",
             .label = "velocity filter cut-off",
             .unit = "Hz",
             .range = {.min = 0.0, .max = 1.0e5, .minOpen = true},
             .doc = "cut-off of the first-order low-pass on the difference (velocity filtered)"}),
        field<&SensorParams::seed>(
            {.name = "seed",
             .label = "noise seed",
             .range = {.min = 1.0, .max = 2147483647.0},
             .doc = "seed of the angle noise's stream: the same seed, the same noise; a sweep "
                    "adds the point's index (docs/model.md §10)",
             .needsReset = true}),
    }};
    return table;
}

std::span<const ChoiceField<SensorParams>> SensorParams::choices() {
    static const std::array<ChoiceField<SensorParams>, 1> table{{
        {"velocity",
         "measured velocity: exact (the true rates), difference (backward difference of the "
         "measured angles over one period), filtered (that difference through a first-order "
         "low-pass of cut-off velocityCutoff)",
         kVelocitySourceNames.names(), [](const SensorParams& p) { return toString(p.velocity); },
         [](SensorParams& p, std::string_view s) { return parseVelocitySource(s, p.velocity); },
         true, "velocity", kVelocitySourceNames.titles()},
    }};
    return table;
}

bool SensorParams::uses(std::string_view name) const {
    if (name == "velocityCutoff") return velocity == VelocitySource::Filtered;
    if (name == "seed") return noise > 0.0;
    return true;
}

void Sensor::setParams(const SensorParams& p, double dt) {
    const int delay = p_.delay;
    const int seed = p_.seed;
    const VelocitySource velocity = p_.velocity;
    p_ = p;
    p_.delay = delay;  // the line's length and the stream change only at reset()
    p_.seed = seed;
    p_.velocity = velocity;
    dt_ = dt;
    ideal_ = p_.ideal();
    step_ = p_.resolution > 0 ? 2.0 * std::numbers::pi / p_.resolution : 0.0;
    countsPerRad_ = p_.resolution > 0 ? p_.resolution / (2.0 * std::numbers::pi) : 0.0;
    rate_ = 1.0 / dt;
    // ẏ = 2π f_c (u − y) with u held over the period: y ← y + (1 − e^(−2π f_c dt)) (u − y).
    alpha_ = -std::expm1(-2.0 * std::numbers::pi * p_.velocityCutoff * dt);
}

void Sensor::reset(const SensorParams& p, double dt, const ArmState& x0) {
    p_ = p;
    setParams(p, dt);
    random_ = Random(static_cast<std::uint64_t>(p.seed), kSensorStream);
    ArmState first{Vec2(quantize(x0.q(0)), quantize(x0.q(1))), x0.dq};
    if (p_.velocity != VelocitySource::Exact) first.dq = Vec2::Zero();
    line_.assign(static_cast<std::size_t>(p_.delay) + 1, first);
    head_ = 0;
    lastAngle_ = first.q;
    filtered_ = Vec2::Zero();
}

double Sensor::quantize(double q) const {
    if (step_ == 0.0) return q;
    // To the nearest count (ties to even) by adding and taking away 1.5·2⁵²: two additions
    // instead of a call of nearbyint, which saves and restores the floating-point state. Exact
    // for |counts| < 2⁵¹, far beyond any angle of the arm (the divergence guard stops at
    // 10³ rad).
    constexpr double kShift = 0x1.8p52;
    const double counts = q * countsPerRad_;
    if (!(std::abs(counts) < 0x1.0p51)) return std::nearbyint(counts) * step_;
    return ((counts + kShift) - kShift) * step_;
}

ArmState Sensor::measureReal(const ArmState& x) {
    double q0 = x.q(0), q1 = x.q(1);
    if (p_.noise > 0.0) {
        q0 += p_.noise * random_.normal();  // joint 1's draw first, then joint 2's
        q1 += p_.noise * random_.normal();
    }
    // Built from two registers: writing the angles one by one into m.q and reading the pair
    // back as one vector stalls on store forwarding, which cost more than the rest.
    ArmState m;
    m.q = Vec2(quantize(q0), quantize(q1));
    switch (p_.velocity) {
        case VelocitySource::Exact:
            m.dq = x.dq;
            break;
        case VelocitySource::Difference:
            m.dq = (m.q - lastAngle_) * rate_;
            break;
        case VelocitySource::Filtered:
            filtered_ += alpha_ * ((m.q - lastAngle_) * rate_ - filtered_);
            m.dq = filtered_;
            break;
    }
    lastAngle_ = m.q;
    // The delay line: the reading of `delay` steps ago leaves as this one enters.
    line_[head_] = m;
    head_ = head_ + 1 == line_.size() ? 0 : head_ + 1;
    return line_[head_];
}

std::vector<double> Sensor::saveState() const {
    // The stream, the last angles, the filter, then the line from its oldest reading.
    std::vector<double> out;
    out.reserve(6 + 4 * line_.size());
    const auto r = random_.save();
    out.insert(out.end(), {r[0], r[1], lastAngle_(0), lastAngle_(1), filtered_(0), filtered_(1)});
    for (std::size_t i = 0; i < line_.size(); ++i) {
        const ArmState& m = line_[(head_ + i) % line_.size()];
        out.insert(out.end(), {m.q(0), m.q(1), m.dq(0), m.dq(1)});
    }
    return out;
}

void Sensor::loadState(std::span<const double> s) {
    const std::size_t want = 6 + 4 * (static_cast<std::size_t>(p_.delay) + 1);
    if (s.size() != want)
        throw std::invalid_argument("sensor: a state of " + std::to_string(s.size()) +
                                    " numbers, expected " + std::to_string(want));
    random_.load(s[0], s[1]);
    lastAngle_ = Vec2(s[2], s[3]);
    filtered_ = Vec2(s[4], s[5]);
    line_.resize(static_cast<std::size_t>(p_.delay) + 1);
    head_ = 0;
    for (std::size_t i = 0; i < line_.size(); ++i) {
        const double* v = &s[6 + 4 * i];
        line_[i] = {Vec2(v[0], v[1]), Vec2(v[2], v[3])};
    }
}

}  // namespace sa
