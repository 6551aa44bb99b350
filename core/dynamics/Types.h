#pragma once
/// @file Types.h
/// Small vector types shared by every room of the core.

#include <Eigen/Core>

namespace sa {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

/// Joint state in the paper's absolute angles: q measured from the upward vertical (NOTES §1).
struct ArmState {
    Vec2 q = Vec2::Zero();   ///< rad
    Vec2 dq = Vec2::Zero();  ///< rad/s
};

}  // namespace sa
