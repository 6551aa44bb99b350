#pragma once
/// @file SurfaceCurve.h
/// The sliding surface S(e, ė) = 0 of a law as a curve in the phase plane (e, ė),
/// for drawing: the line ė = −λe of a linear surface, the curve of eq. (9) for the
/// NFTSMC, those of the terminal surfaces.

#include <utility>
#include <vector>

#include "control/ControllerRegistry.h"

namespace sa {

/// The ė on S(e, ė) = 0 for the given e, found by bisection in [−limit, limit]
/// (every surface here increases with ė); false when S does not change sign there.
bool surfaceRateAt(const ControllerEntry& law, const ControlParams& p, double e, double limit,
                   double& de);

/// n points (e, ė) of S = 0 for e evenly spaced in [e0, e1], skipping the e whose ė
/// lies outside ±limit; empty for a law without a sliding surface (ctc).
std::vector<std::pair<double, double>> surfaceCurve(const ControllerEntry& law,
                                                    const ControlParams& p, double e0, double e1,
                                                    int n, double limit);

}  // namespace sa
