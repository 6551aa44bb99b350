#pragma once
/// @file Random.h
/// The core's one random generator: SplitMix64 (Steele, Lea, Flood 2014) for the bits and
/// Marsaglia and Tsang's ziggurat (J. Stat. Softw. 5(8), 2000) for Gaussian draws. Written
/// out, not taken from <random>, whose distributions differ between standard libraries: the
/// same seed gives the same numbers on every machine (docs/model.md §10).

#include <array>
#include <cstdint>

namespace sa {

/// A seeded stream of uniform and standard normal numbers; its whole state is one 64-bit word.
class Random {
  public:
    /// The stream of `seed` in channel `stream`: different channels of one seed (the sensor's,
    /// the disturbance's) are unrelated streams.
    explicit Random(std::uint64_t seed = 0, std::uint64_t stream = 0);

    /// 64 uniform random bits.
    std::uint64_t bits() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    /// Uniform in (0, 1): 53 random bits, never 0 (a logarithm takes it).
    double uniform() { return (static_cast<double>(bits() >> 11) + 0.5) * 0x1.0p-53; }
    /// A standard normal draw (mean 0, variance 1).
    double normal() {
        const std::uint64_t b = bits();
        const auto i = static_cast<std::size_t>(b & 127u);
        const auto h = static_cast<std::int32_t>(static_cast<std::uint32_t>(b >> 32));
        // About 98.8 % of the draws end here: inside layer i's rectangle.
        if (static_cast<std::uint32_t>(h < 0 ? -static_cast<std::int64_t>(h) : h) < kTables.k[i])
            return h * kTables.w[i];
        return normalTail(h, i);
    }

    /// The state as two exact doubles (its high and low 32 bits), for a snapshot.
    [[nodiscard]] std::array<double, 2> save() const;
    /// Puts back a state save() gave.
    void load(double high, double low);

  private:
    struct Tables {
        std::array<std::uint32_t, 128> k{};
        std::array<double, 128> w{}, f{};
    };
    static Tables makeTables();
    static const Tables kTables;

    double normalTail(std::int32_t h, std::size_t i);

    std::uint64_t state_;
};

}  // namespace sa
