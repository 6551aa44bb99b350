#include "sim/Disturbance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "math/SinCos.h"

namespace sa {

namespace {
constexpr std::uint64_t kDisturbanceStream = 2;  // the sensor's noise is stream 1
}

std::string_view toString(DisturbanceKind k) {
    return kDisturbanceNames.nameOf(k);
}

bool parseDisturbance(std::string_view s, DisturbanceKind& out) {
    return kDisturbanceNames.parse(s, out);
}

std::span<const Field<DisturbanceParams>> DisturbanceParams::fields() {
    static const std::array<Field<DisturbanceParams>, 9> table{{
        field<&DisturbanceParams::amplitude>({.name = "amplitude",
                                              .symbol = "A",
                                              .label = "scale",
                                              .range = {.min = 0.0, .max = 1000.0},
                                              .doc = "scale of Γ_ext = A (0.2 sin ωt + 0.1 sin "
                                                     "2ωt); 1 is the paper's, 0 turns it off"}),
        field<&DisturbanceParams::frequency>(
            {.name = "frequency",
             .symbol = "ω",
             .label = "frequency",
             .unit = "rad/s",
             .range = {.min = 0.0, .max = 1000.0},
             .doc = "angular frequency of Γ_ext; 1 is the paper's"}),
        field<&DisturbanceParams::start>({.name = "start",
                                          .symbol = "t₀",
                                          .label = "start",
                                          .unit = "s",
                                          .range = {.min = 0.0, .max = 86400.0},
                                          .doc = "when the step or the impulse begins"}),
        field<&DisturbanceParams::level>({.name = "level",
                                          .label = "step height",
                                          .unit = "N·m",
                                          .range = {.min = -1000.0, .max = 1000.0},
                                          .doc = "the step's torque on each joint from start on"}),
        field<&DisturbanceParams::area>(
            {.name = "area",
             .label = "impulse area",
             .unit = "N·m·s",
             .range = {.min = -1000.0, .max = 1000.0},
             .doc = "the impulse's integral ∫Γ_ext dt on each joint: a pulse of area/width"}),
        field<&DisturbanceParams::width>({.name = "width",
                                          .label = "impulse width",
                                          .unit = "s",
                                          .range = {.min = 0.0, .max = 100.0, .minOpen = true},
                                          .doc = "the impulse's duration, from start"}),
        field<&DisturbanceParams::sigma>(
            {.name = "sigma",
             .symbol = "σ_d",
             .label = "noise deviation",
             .unit = "N·m",
             .range = {.min = 0.0, .max = 1000.0},
             .doc = "standard deviation of the noise on each joint (independent joints)"}),
        field<&DisturbanceParams::bandwidth>(
            {.name = "bandwidth",
             .label = "noise bandwidth",
             .unit = "Hz",
             .range = {.min = 0.0, .max = 1.0e5, .minOpen = true},
             .doc = "cut-off of the first-order process the noise is: correlation "
                    "e^(−2π·bandwidth·|Δt|)"}),
        field<&DisturbanceParams::seed>(
            {.name = "seed",
             .label = "noise seed",
             .range = {.min = 1.0, .max = 2147483647.0},
             .doc = "seed of the noise's stream: the same seed, the same noise; a sweep adds the "
                    "point's index (docs/model.md §10)",
             .needsReset = true}),
    }};
    return table;
}

std::span<const ChoiceField<DisturbanceParams>> DisturbanceParams::choices() {
    static const std::array<ChoiceField<DisturbanceParams>, 1> table{{
        {"kind",
         "shape of Γ_ext on each joint: sines (the paper's A (0.2 sin ωt + 0.1 sin 2ωt)), step "
         "(level from start on), impulse (area over width from start), noise (Gaussian of "
         "sigma, band-limited to bandwidth, seeded)",
         kDisturbanceNames.names(), [](const DisturbanceParams& p) { return toString(p.kind); },
         [](DisturbanceParams& p, std::string_view s) { return parseDisturbance(s, p.kind); },
         false, "disturbance", kDisturbanceNames.titles()},
    }};
    return table;
}

bool DisturbanceParams::uses(std::string_view name) const {
    using K = DisturbanceKind;
    if (name == "amplitude" || name == "frequency") return kind == K::Sines;
    if (name == "start") return kind == K::Step || kind == K::Impulse;
    if (name == "level") return kind == K::Step;
    if (name == "area" || name == "width") return kind == K::Impulse;
    if (name == "sigma" || name == "bandwidth" || name == "seed") return kind == K::Noise;
    return true;
}

namespace {

// The part of [t, t + dt) from a on, over dt (1 or 0 for dt = 0).
double fractionAfter(double a, double t, double dt) {
    if (dt <= 0.0) return t >= a ? 1.0 : 0.0;
    return std::clamp((t + dt - a) / dt, 0.0, 1.0);
}

}  // namespace

Vec2 disturbance(const DisturbanceParams& p, double t, double dt) {
    double d = 0.0;
    switch (p.kind) {
        case DisturbanceKind::Sines: {
            // Section V: Γ_ext(t) = 0.2 sin t + 0.1 sin 2t on each joint.
            // 0.1 sin 2ωt = 0.2 sin ωt cos ωt: one sincos instead of two sines.
            const double wt = p.frequency * t;
            const SinCos sc = SinCos::of(wt);
            d = p.amplitude * 0.2 * sc.s * (1.0 + sc.c);
            break;
        }
        case DisturbanceKind::Step:
            d = p.level * fractionAfter(p.start, t, dt);
            break;
        case DisturbanceKind::Impulse:
            // The pulse's share of the period: its height area/width times the overlap.
            d = p.area / p.width *
                (fractionAfter(p.start, t, dt) - fractionAfter(p.start + p.width, t, dt));
            break;
        case DisturbanceKind::Noise:
            break;  // stateful: DisturbanceSource
    }
    return {d, d};
}

void DisturbanceSource::reset(const DisturbanceParams& p, double dt) {
    random_ = Random(static_cast<std::uint64_t>(p.seed), kDisturbanceStream);
    x_ = Vec2::Zero();
    cachedB_ = -1.0;
    // Stationary from the start: the first value is a draw of the process's own law.
    if (p.kind == DisturbanceKind::Noise) {
        x_ = Vec2(random_.normal(), random_.normal());
        (void)dt;
    }
}

Vec2 DisturbanceSource::nextNoise(const DisturbanceParams& p, double dt) {
    if (p.bandwidth != cachedB_ || dt != cachedDt_) {
        // x' = −2πB x + white noise, sampled at dt: x ← φ x + √(1 − φ²) w, φ = e^(−2πB dt).
        cachedB_ = p.bandwidth;
        cachedDt_ = dt;
        phi_ = std::exp(-2.0 * std::numbers::pi * p.bandwidth * dt);
        kick_ = std::sqrt(-std::expm1(-4.0 * std::numbers::pi * p.bandwidth * dt));
    }
    const Vec2 held = p.sigma * x_;
    const double w0 = random_.normal(), w1 = random_.normal();
    x_ = phi_ * x_ + kick_ * Vec2(w0, w1);
    return held;
}

std::vector<double> DisturbanceSource::saveState() const {
    const auto r = random_.save();
    return {r[0], r[1], x_(0), x_(1)};
}

void DisturbanceSource::loadState(std::span<const double> state) {
    if (state.size() != 4)
        throw std::invalid_argument("disturbance: a state of " + std::to_string(state.size()) +
                                    " numbers, expected 4");
    random_.load(state[0], state[1]);
    x_ = Vec2(state[2], state[3]);
    cachedB_ = -1.0;
}

}  // namespace sa
