#pragma once
/// @file Types.h
/// The joint state shared by every room of the core.

#include "math/Vec.h"

namespace sa {

/// Joint state in the paper's absolute angles: q measured from the upward vertical (docs/model.md
/// §1).
struct ArmState {
    Vec2 q = Vec2::Zero();   ///< rad
    Vec2 dq = Vec2::Zero();  ///< rad/s
};

}  // namespace sa
