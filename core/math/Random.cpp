#include "math/Random.h"

#include <cmath>

namespace sa {

namespace {
// The ziggurat of 128 layers for exp(−x²/2): r is the start of the tail, v the area of
// each layer (Marsaglia and Tsang 2000, section 3).
constexpr double kR = 3.442619855899;
constexpr double kV = 9.91256303526217e-3;
constexpr double kM = 2147483648.0;  // 2³¹: the draws' signed 32 bits
}  // namespace

const Random::Tables Random::kTables = Random::makeTables();

Random::Tables Random::makeTables() {
    Tables t;
    double d = kR, tn = kR;
    const double q = kV / std::exp(-0.5 * d * d);
    t.k[0] = static_cast<std::uint32_t>((d / q) * kM);
    t.k[1] = 0;
    t.w[0] = q / kM;
    t.w[127] = d / kM;
    t.f[0] = 1.0;
    t.f[127] = std::exp(-0.5 * d * d);
    for (int i = 126; i >= 1; --i) {
        d = std::sqrt(-2.0 * std::log(kV / d + std::exp(-0.5 * d * d)));
        t.k[static_cast<std::size_t>(i + 1)] = static_cast<std::uint32_t>((d / tn) * kM);
        tn = d;
        t.f[static_cast<std::size_t>(i)] = std::exp(-0.5 * d * d);
        t.w[static_cast<std::size_t>(i)] = d / kM;
    }
    return t;
}

Random::Random(std::uint64_t seed, std::uint64_t stream)
    : state_(seed ^ (stream * 0xD1B54A32D192ED03ull)) {
    bits();  // the first output of a fresh state mixes seed and stream
}

double Random::normalTail(std::int32_t h, std::size_t i) {
    for (;;) {
        const double x = h * kTables.w[i];
        if (i == 0) {
            // Beyond r: Marsaglia's exponential method for the tail.
            double tx = 0.0, ty = 0.0;
            do {
                tx = -std::log(uniform()) / kR;
                ty = -std::log(uniform());
            } while (ty + ty < tx * tx);
            return h > 0 ? kR + tx : -kR - tx;
        }
        // Between the rectangle and the curve: accept under exp(−x²/2).
        if (kTables.f[i] + uniform() * (kTables.f[i - 1] - kTables.f[i]) < std::exp(-0.5 * x * x))
            return x;
        const std::uint64_t b = bits();
        i = static_cast<std::size_t>(b & 127u);
        h = static_cast<std::int32_t>(static_cast<std::uint32_t>(b >> 32));
        if (static_cast<std::uint32_t>(h < 0 ? -static_cast<std::int64_t>(h) : h) < kTables.k[i])
            return h * kTables.w[i];
    }
}

std::array<double, 2> Random::save() const {
    return {static_cast<double>(state_ >> 32), static_cast<double>(state_ & 0xFFFFFFFFull)};
}

void Random::load(double high, double low) {
    state_ = (static_cast<std::uint64_t>(high) << 32) | static_cast<std::uint64_t>(low);
}

}  // namespace sa
