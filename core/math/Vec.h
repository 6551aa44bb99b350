#pragma once
/// @file Vec.h
/// The small fixed-size vector and matrix types every room of the core uses.

#include <Eigen/Core>

namespace sa {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

}  // namespace sa
