#include "dynamics/Plant.h"

#include <array>

#include "dynamics/AnalyticPlant.h"
#include "dynamics/BulletPlant.h"

namespace sa {

std::string_view toString(PlantKind k) {
    return kPlantKindNames.nameOf(k);
}

bool parsePlantKind(std::string_view s, PlantKind& out) {
    return kPlantKindNames.parse(s, out);
}

std::span<const Field<PlantParams>> PlantParams::fields() {
    static const std::array<Field<PlantParams>, 2> table{{
        field<&PlantParams::substeps>({.name = "substeps",
                                       .label = "substeps per period",
                                       .range = {.min = 1.0, .max = 100.0},
                                       .doc = "integrator steps per control period",
                                       .integer = true,
                                       .needsReset = true}),
        field<&PlantParams::bulletRK4>(
            {.name = "bulletRK4",
             .label = "Bullet, RK4 integrator",
             .range = {.min = 0.0, .max = 1.0},
             .doc = "Bullet plant only: integrate with btMultiBody's RK4 (fourth order, ~10x the "
                    "cost) instead of its semi-implicit Euler (first order)",
             .integer = true,
             .needsReset = true}),
    }};
    return table;
}

bool PlantParams::uses(std::string_view name) const {
    return name != "bulletRK4" || kind == PlantKind::Bullet;
}

std::span<const ChoiceField<PlantParams>> PlantParams::choices() {
    static const std::array<ChoiceField<PlantParams>, 1> table{{
        {"kind",
         "simulator of the real arm: bullet (btMultiBody, semi-implicit Euler), analytic (RK4 on "
         "the correct model), paper (RK4 on the paper's printed equations, wrong Coriolis sign)",
         kPlantKindNames.names(), [](const PlantParams& p) { return toString(p.kind); },
         [](PlantParams& p, std::string_view s) { return parsePlantKind(s, p.kind); }, true,
         "simulator", kPlantKindNames.titles()},
    }};
    return table;
}

std::unique_ptr<Plant> makePlant(const PlantParams& pp, const ArmParams& arm,
                                 const FrictionParams& friction) {
    validate(pp, "plant");
    std::unique_ptr<Plant> plant;
    switch (pp.kind) {
        case PlantKind::Bullet:
            plant = std::make_unique<BulletPlant>(arm, pp.substeps, pp.bulletRK4);
            break;
        case PlantKind::Analytic:
            plant = std::make_unique<AnalyticPlant>(arm, CoriolisForm::Correct, pp.substeps);
            break;
        case PlantKind::Paper:
            plant = std::make_unique<AnalyticPlant>(arm, CoriolisForm::AsPrinted, pp.substeps);
            break;
    }
    if (plant) plant->setFriction(friction);
    return plant;
}

}  // namespace sa
