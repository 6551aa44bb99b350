#pragma once
/// @file Fsmc.h
/// Fuzzy sliding mode control (paper's ref. [2], Hamzaoui et al. 2004): a linear
/// surface, the nominal model's equivalent control and a type-1 fuzzy switching function.

#include "control/LinearSurfaceSmc.h"

namespace sa {

/// The type-1 fuzzy switching function of x = s/φ: rules N → −1, Z → 0, P → +1;
/// triangular input sets N, Z, P peaked at −1, 0, +1 (N and P shouldered beyond ±1),
/// output triangles of half-width 1 at −1, 0, +1, min implication, max aggregation and
/// centre-of-gravity defuzzification (the paper's choice). Odd, monotone, equal to ±1
/// for |x| ≥ 1; unlike sat(x) it is not linear inside the layer. Computed exactly.
double fuzzySwitching(double x);

/// FSMC: the linear-surface law with w = fuzzySwitching(s/φ), φ = λ·boundaryLayer the
/// same layer as smc's; controller.switching does not apply.
class Fsmc final : public LinearSurfaceSmc {
  public:
    Fsmc(const ControlParams& p, std::shared_ptr<const NominalModel> model);

  private:
    [[nodiscard]] double switchingTerm(double s, double layer) const override;
};

}  // namespace sa
