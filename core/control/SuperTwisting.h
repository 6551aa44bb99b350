#pragma once
/// @file SuperTwisting.h
/// The Lyapunov certificate of the super-twisting algorithm (docs/model.md §6): the
/// quadratic function of Moreno and Osorio (2008, 2012) and the convergence-time bound
/// it gives under a perturbation of bounded derivative.

namespace sa {

/// For x₁ = s, x₂ = v + D: ẋ₁ = −k₁|x₁|^½ sign(x₁) + x₂, ẋ₂ = −k₂ sign(x₁) + Ḋ, |Ḋ| ≤ L.
/// With ζ = (|x₁|^½ sign(x₁), x₂), V = ζᵀPζ, P = ½[[4k₂ + k₁², −k₁], [−k₁, 2]], and
/// V̇ ≤ −γ V^½ whenever γ > 0, so ζ reaches 0 by T ≤ 2 V^½(0) / γ.
struct StaCertificate {
    double p11 = 0.0, p12 = 0.0, p22 = 0.0;  ///< P
    /// min over ‖ζ‖ = 1 of −(ζᵀ(AᵀP + PA)ζ + 2L|ζ₁||(Pζ)₂|): positive when V certifies
    double wMin = 0.0;
    double gamma = 0.0;  ///< wMin / √λmax(P); ≤ 0 when V does not certify finite time

    /// V at (s, x₂).
    [[nodiscard]] double lyapunov(double s, double x2) const;
    /// T ≤ 2 V^½(s, x₂) / γ, s; infinity when γ ≤ 0.
    [[nodiscard]] double timeBound(double s, double x2) const;
};

/// The certificate for gains k₁, k₂ and perturbation-rate bound L (exact, no sampling).
StaCertificate staCertificate(double k1, double k2, double L);

}  // namespace sa
