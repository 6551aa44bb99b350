#pragma once
/// @file Sensor.h
/// What the controller measures of the arm: encoder angles with noise, quantization and
/// delay, and a velocity that is exact, a backward difference or a filtered difference
/// (docs/model.md §10).

#include <span>
#include <string_view>
#include <vector>

#include "dynamics/Types.h"
#include "math/Random.h"
#include "params/EnumNames.h"
#include "params/Param.h"

namespace sa {

/// How the measured velocity is obtained.
enum class VelocitySource {
    Exact,       ///< "exact": the true joint rates (delayed with the angles)
    Difference,  ///< "difference": backward difference of the measured angles
    Filtered,    ///< "filtered": that difference through a first-order low-pass
};

/// The names of the velocity sources in scenario files.
inline constexpr auto kVelocitySourceNames = enumNames<VelocitySource>({
    {VelocitySource::Exact, "exact", "Exact joint rates"},
    {VelocitySource::Difference, "difference", "Backward difference of the angles"},
    {VelocitySource::Filtered, "filtered", "Filtered backward difference"},
});

std::string_view toString(VelocitySource v);
/// Parses a name of kVelocitySourceNames; returns false otherwise.
bool parseVelocitySource(std::string_view s, VelocitySource& out);

/// The sensor between the arm and the controller; the defaults are the ideal sensor of the
/// paper (the exact state, at once).
struct SensorParams {
    double noise = 0.0;  ///< rad, standard deviation of Gaussian noise on each angle
    int resolution = 0;  ///< encoder counts per revolution; 0 = not quantized
    int delay = 0;       ///< whole control periods between measurement and control
    VelocitySource velocity = VelocitySource::Exact;
    double velocityCutoff = 50.0;  ///< Hz, cut-off of the low-pass (filtered)
    int seed = 1;                  ///< seed of the noise's stream

    static std::span<const Field<SensorParams>> fields();
    static std::span<const ChoiceField<SensorParams>> choices();
    void check(std::string_view) const {}
    /// False for the cut-off unless the velocity is filtered, and for the seed without noise.
    [[nodiscard]] bool uses(std::string_view name) const;
    /// The paper's sensor: the controller sees the true state of the same step.
    [[nodiscard]] bool ideal() const {
        return noise == 0.0 && resolution == 0 && delay == 0 && velocity == VelocitySource::Exact;
    }

    bool operator==(const SensorParams&) const = default;
};

/// The measurement chain of both joints. Each control step measure() reads the true state:
/// angle + noise, quantized to 2π/counts (to the nearest count), then the velocity estimate,
/// then a delay line of `delay` periods. Allocates only in reset().
class Sensor {
  public:
    /// Sets the parameters for the next measure(); a new delay or seed waits for reset().
    void setParams(const SensorParams& p, double dt);
    /// Starts the chain at the state x0, read without noise: the delay line is full of that
    /// reading (its velocity x0's for `exact`, 0 for the differences), the noise's stream
    /// starts afresh.
    void reset(const SensorParams& p, double dt, const ArmState& x0);
    /// The measurement the controller gets at this step from the true state x.
    ArmState measure(const ArmState& x) {
        if (ideal_) return x;
        return measureReal(x);
    }

    /// Everything the chain keeps between steps, as plain numbers (docs/model.md §9).
    [[nodiscard]] std::vector<double> saveState() const;
    /// Puts back what saveState() gave; throws std::invalid_argument for a count that does
    /// not fit the delay.
    void loadState(std::span<const double> state);

  private:
    ArmState measureReal(const ArmState& x);
    [[nodiscard]] double quantize(double q) const;

    SensorParams p_;
    bool ideal_ = true;
    double dt_ = 1e-3;
    double step_ = 0.0;  // rad per count, 0 when not quantized
    double countsPerRad_ = 0.0;
    double rate_ = 1e3;   // 1/dt
    double alpha_ = 1.0;  // the low-pass's gain per period
    Random random_;
    std::vector<ArmState> line_;  // the delay line, delay + 1 readings
    std::size_t head_ = 0;        // where the newest reading goes
    Vec2 lastAngle_ = Vec2::Zero();
    Vec2 filtered_ = Vec2::Zero();
};

}  // namespace sa
