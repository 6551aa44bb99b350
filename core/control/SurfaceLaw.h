#pragma once
/// @file SurfaceLaw.h
/// The shell of the laws on a surface of their own (nftsmc, tsmc, ntsmc): they differ only
/// in S and ë_eq per joint, and share the rest.

#include "control/ModelBasedController.h"
#include "control/ReachingLaw.h"

namespace sa {

/// A law whose S and ë_eq are per-joint functions of (e, ė) on the gains of the
/// ControlParams member Surface: compute() through perJointSlidingMode and the boundary
/// layer in the units of its S. Law provides static slidingSurface(surface, e, ė) and
/// equivalentErrorAcceleration(surface, e, ė), or jointSurface(surface, e, ė) giving both
/// at once, from which this shell gives the other two.
template <class Law, auto Surface>
class SurfaceLaw : public ModelBasedController {
  public:
    /// The gains of the surface, e.g. TsmcParams.
    using SurfaceParams = typename detail::MemberOf<decltype(Surface)>::Type;

    [[nodiscard]] ControlOutput compute(const ArmState& x, const ReferenceSample& r,
                                        double) const final {
        return perJointSlidingMode<Law>(params().*Surface, params(), model(), x, r);
    }
    /// The boundary layer in the units of this law's S: its value at e = φ, ė = 0, so
    /// every law's layer allows the same band of position error φ (controller.boundaryLayer).
    static double layerWidth(const ControlParams& p) {
        return Law::slidingSurface(p.*Surface, p.controller.boundaryLayer, 0.0);
    }
    /// S for one joint, of a law that gives jointSurface.
    static double slidingSurface(const SurfaceParams& p, double e, double de) requires requires {
        Law::jointSurface(p, e, de);
    }
    { return Law::jointSurface(p, e, de).S; }
    /// The error acceleration that keeps Ṡ = 0 for one joint, of a law that gives
    /// jointSurface.
    static double equivalentErrorAcceleration(const SurfaceParams& p, double e,
                                              double de) requires requires {
        Law::jointSurface(p, e, de);
    }
    { return Law::jointSurface(p, e, de).ddeEq; }

  protected:
    using ModelBasedController::ModelBasedController;
};

}  // namespace sa
