#pragma once
/// @file FiniteTimeBound.h
/// The reaching-time bound of section IV, eqs. (21)–(23).

#include <string>

#include "control/ControlParams.h"

namespace sa {

/// t_c ≤ (2/β₁) ln((β₁ V^½(0) + β₂)/β₂) with β₁ = 2β k01 k2 |ė|^(β−1) and
/// β₂ = √2 β k02 k2 |ė|^(β−1), evaluated at the initial state of one joint.
struct FiniteTimeBound {
    double beta1 = 0.0;
    double beta2 = 0.0;
    double v0 = 0.0;  ///< V(0) = S(0)²/2
    double tc = 0.0;  ///< s; infinity when the bound does not exist
    bool finite = false;
    std::string note;  ///< why the bound is or is not finite
};

/// The bound for one joint with initial error e0 and error rate de0.
FiniteTimeBound finiteTimeBound(const NftsmcParams& surface, const ReachingParams& reaching,
                                double e0, double de0);

}  // namespace sa
