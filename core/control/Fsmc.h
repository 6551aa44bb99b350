#pragma once
/// @file Fsmc.h
/// The paper's FSMC, its ref. [2] (Hamzaoui, Essounbouli, Zaytoon 2004): an adaptive fuzzy
/// sliding mode controller that knows no model of the arm. Where that paper's equations
/// were not at hand this is the standard indirect adaptive fuzzy SMC of its family
/// (Wang's fuzzy basis functions); docs/model.md §7 gives the equations and the choices.

#include <array>
#include <limits>

#include "control/Controller.h"

namespace sa {

/// Model-free adaptive FSMC, per joint i with s = ė + λe and ë = f(x) + g(x)u:
/// f̂ = θ_fᵀξ(q), ĝ = θ_gᵀξ(q) on 25 fuzzy basis functions ξ of (q₁, q₂) (5 Gaussian sets per
/// angle, product t-norm, normalised), u = [q̈d − λė − f̂ − k₀₁s − K̂ w(s/φ)] / ĝ with w the
/// three-rule fuzzy switching function, and the Lyapunov laws θ̇_f = γ_f s ξ,
/// θ̇_g = γ_g s ξ u, K̂̇ = γ_K s w, each projected onto its box (docs/model.md §7).
/// The parameters are the law's state: they start neutral (θ_f = 0, θ_g = g₀, K̂ = 0),
/// advance() adapts them, reset() restores them. The nominal model is never read.
class Fsmc final : public Controller {
  public:
    static constexpr int kSetsPerAngle = 5;
    static constexpr int kRules = kSetsPerAngle * kSetsPerAngle;
    using Basis = std::array<double, kRules>;

    /// The adaptive parameters of one joint.
    struct Joint {
        Basis thetaF{};  ///< consequents of f̂, rad/s²
        Basis thetaG{};  ///< consequents of ĝ, rad/(s²·N·m)
        double k = 0.0;  ///< switching gain K̂, rad/s²
    };

    /// The model argument is accepted for the factory's sake and ignored.
    Fsmc(const ControlParams& p, std::shared_ptr<const NominalModel> model);

    [[nodiscard]] ControlOutput compute(const ArmState& x, const ReferenceSample& r,
                                        double t) const override;
    void advance(const ArmState& x, const ReferenceSample& r, const Vec2& applied,
                 double dt) override;
    void reset() override;
    /// ‖(θ_f, θ_g, K̂)‖ per joint.
    [[nodiscard]] Vec2 stateNorm() const override;
    /// Per joint θ_f (25), θ_g (25), K̂: 102 numbers.
    [[nodiscard]] std::vector<double> saveState() const override;
    void loadState(std::span<const double> state) override;
    void setParams(const ControlParams& p) override { params_ = p; }
    [[nodiscard]] ControllerKind kind() const override { return ControllerKind::Fsmc; }

    [[nodiscard]] const std::array<Joint, 2>& parameters() const { return joints_; }
    /// The fuzzy basis functions ξ(q): Gaussian sets centred at −2, −1, 0, 1, 2 rad with
    /// σ = 0.5 rad on each angle, product of the two memberships, normalised to sum 1.
    static Basis basis(const Vec2& q);

  private:
    /// basis(q), remembered for the last q: compute() and advance() of one control step
    /// read the same state. A cache of a pure function, not state of the law.
    [[nodiscard]] const Basis& basisAt(const Vec2& q) const;

    ControlParams params_;
    std::array<Joint, 2> joints_{};
    mutable Vec2 memoQ_ = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
    mutable Basis memoXi_{};
};

}  // namespace sa
