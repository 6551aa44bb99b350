#pragma once
/// @file FuzzyNominalModel.h
/// The paper's Type-2 fuzzy nominal model built from local linear models
/// (section V). The derivation is written out in FuzzyNominalModel.cpp and the README.

#include <array>
#include <span>
#include <string_view>
#include <vector>

#include "dynamics/NominalModel.h"
#include "fuzzy/RuleBase.h"
#include "fuzzy/TypeReducer.h"
#include "params/Param.h"

namespace sa {

/// Settings of the fuzzy nominal model.
struct FuzzyModelParams {
    int setsPerJoint = 3;                ///< IT2 sets per joint; rules = setsPerJoint²
    double footprint = 0.2;              ///< width of the footprint of uncertainty, [0, 0.9]
    double domain = 1.5707963267948966;  ///< q1, q2 ∈ [−domain, domain] (π/2 in the paper)
    TypeReducerKind reducer = TypeReducerKind::Paper;
    bool exactCoriolis = false;  ///< add the exact nominal C0 q̇ (local linear models have none)

    static std::span<const Field<FuzzyModelParams>> fields();
    static std::span<const ChoiceField<FuzzyModelParams>> choices();
    void check(std::string_view) const {}

    bool operator==(const FuzzyModelParams&) const = default;
};

/// Largest rule base the model supports (7 × 7), so evaluation needs no allocation.
inline constexpr int kMaxFuzzyRules = 49;

/// M̂ and Ĝ blended from the local linear models at the rules' equilibrium points.
class FuzzyNominalModel final : public NominalModel {
  public:
    FuzzyNominalModel(const ArmParams& nominal, const FuzzyModelParams& params);

    [[nodiscard]] Mat2 inertia(const Vec2& q) const override;
    [[nodiscard]] Vec2 coriolisTimesVelocity(const Vec2& q, const Vec2& dq) const override;
    [[nodiscard]] Vec2 gravity(const Vec2& q) const override;
    /// M̂, Ĉq̇ and Ĝ from one firing of the rule base; for the reducers linear in the
    /// consequents (paper, nie-tan, type1) one set of normalised weights serves all entries.
    [[nodiscard]] NominalTerms evaluate(const Vec2& q, const Vec2& dq) const override;
    [[nodiscard]] std::string_view name() const override { return "type-2 fuzzy"; }

    [[nodiscard]] const GridRuleBase& rules() const { return rules_; }
    [[nodiscard]] const FuzzyModelParams& params() const { return params_; }
    /// The equilibrium point (q1, q2) of each rule, in rule order.
    [[nodiscard]] const std::vector<Vec2>& equilibria() const { return equilibria_; }
    /// Firing intervals of every rule at q (inputs clamped to the domain), for display.
    void firings(const Vec2& q, std::vector<Firing>& out) const;

  private:
    ArmParams nominal_;
    FuzzyModelParams params_;
    GridRuleBase rules_;
    ArmModel exact_;
    std::vector<Vec2> equilibria_;
    // Per rule: M(q_i) (entries 11, 12, 22), G(q_i) and the Jacobian ∂G/∂q at q_i.
    struct LocalModel {
        double m11, m12, m22;
        Vec2 g0;
        Mat2 dG;
    };
    std::vector<LocalModel> local_;
    // The same consequents laid out for evaluate()'s weighted sums: M̂12 per rule, and each
    // local gravity line Ĝk = G(q_i)k + ∂Gk/∂qk (qk − q_ik) as offset + slope qk.
    struct Lines {
        std::array<double, kMaxFuzzyRules> m12{}, g1Offset{}, g1Slope{}, g2Offset{}, g2Slope{};
    } lines_;

    void fireInto(const Vec2& q, std::span<double> lower, std::span<double> upper) const;
};

/// Approximation error of a nominal model against the exact one, over a grid on
/// [−domain, domain]² (gridPerAxis points per axis, ends included): the largest and
/// the RMS absolute error over the entries (all four of M̂, both of Ĝ) and the grid.
struct ModelError {
    double maxInertia = 0.0;  ///< max over entries and grid of |M̂ − M0|
    double rmsInertia = 0.0;
    double maxGravity = 0.0;  ///< max over entries and grid of |Ĝ − G0|, N·m
    double rmsGravity = 0.0;
    double maxRelInertia = 0.0;  ///< maxInertia / max |M0| entry
    double maxRelGravity = 0.0;  ///< maxGravity / max |G0| entry
    double rmsRelInertia = 0.0;  ///< rmsInertia / max |M0| entry
    double rmsRelGravity = 0.0;  ///< rmsGravity / max |G0| entry
};
ModelError approximationError(const NominalModel& model, const ArmParams& nominal, double domain,
                              int gridPerAxis = 61);

}  // namespace sa
