#pragma once
/// @file Plant.h
/// The simulated arm: something that advances the state under a torque.

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "dynamics/ArmParams.h"
#include "dynamics/Friction.h"
#include "dynamics/Types.h"
#include "params/EnumNames.h"
#include "params/Param.h"

namespace sa {

/// Which simulator stands for the real arm.
enum class PlantKind {
    Bullet,    ///< btMultiBody in double precision (the default)
    Analytic,  ///< RK4 on the correct model
    Paper,     ///< RK4 on the paper's printed equations (wrong Coriolis sign)
};

/// The names of the plants in scenario files and on the command line.
inline constexpr auto kPlantKindNames = enumNames<PlantKind>({
    {PlantKind::Bullet, "bullet", "Bullet btMultiBody"},
    {PlantKind::Analytic, "analytic", "RK4 on the correct model"},
    {PlantKind::Paper, "paper", "RK4 on the paper's printed equations"},
});

std::string_view toString(PlantKind k);
/// Parses a name of kPlantKindNames; returns false otherwise.
bool parsePlantKind(std::string_view s, PlantKind& out);

/// Settings of the plant.
struct PlantParams {
    PlantKind kind = PlantKind::Bullet;
    int substeps = 1;        ///< integrator steps per control period
    bool bulletRK4 = false;  ///< Bullet only: btMultiBody's RK4 instead of semi-implicit Euler

    static std::span<const Field<PlantParams>> fields();
    static std::span<const ChoiceField<PlantParams>> choices();
    void check(std::string_view) const {}
    /// True when the field or choice `name` has an effect with the simulator
    /// (bulletRK4 only for Bullet); the window hides the ones that have none.
    [[nodiscard]] bool uses(std::string_view name) const;

    bool operator==(const PlantParams&) const = default;
};

/// Advances the arm's state under a generalized force in the paper's absolute coordinates.
class Plant {
  public:
    virtual ~Plant() = default;
    /// Places the arm at x, at rest in the integrator's memory.
    virtual void reset(const ArmState& x) = 0;
    /// Holds the generalized force Γ (N·m, absolute coordinates) for dt seconds.
    virtual void advance(const Vec2& torque, double dt) = 0;
    [[nodiscard]] virtual ArmState state() const = 0;
    /// Everything the integrator keeps from one control step to the next, as plain numbers in
    /// the plant's own coordinates (docs/model.md §9): what a snapshot keeps of the plant.
    [[nodiscard]] virtual std::vector<double> saveState() const = 0;
    /// Puts back exactly the state saveState() gave (of a plant of the same kind), so that the
    /// next advance() is bit for bit the one it would have been; throws
    /// std::invalid_argument when the count of numbers does not fit.
    virtual void loadState(std::span<const double> state) = 0;
    /// Changes the physical parameters, keeping the current state (used for live uncertainty).
    virtual void setArm(const ArmParams& p) = 0;
    /// Sets the joints' friction, acting from the next advance() (docs/model.md §10).
    virtual void setFriction(const FrictionParams& f) = 0;
    [[nodiscard]] virtual std::string_view name() const = 0;
};

/// Builds the plant of the given kind with the plant's true (perturbed) parameters.
std::unique_ptr<Plant> makePlant(const PlantParams& pp, const ArmParams& arm,
                                 const FrictionParams& friction = {});

}  // namespace sa
