#pragma once
/// @file Envelope.h
/// The conditions a study tunes its laws for: a box of scenarios around one, each side a
/// factor (the model uncertainty, the initial error, the disturbance, the arm's
/// imperfections). Training runs on its corners and centre, validation on points drawn
/// inside it, the stress set on points drawn outside it (docs/study.md).
///
/// Syntax: FACTOR[;FACTOR...], a FACTOR being FIELD=LO..HI[&FIELD=LO..HI...]: the fields
/// of one factor move together, each along its own segment from LO (the factor at 0) to
/// HI (at 1), so "initial.q1=-0.2..0.2&initial.q2=1.2..0.8" is one factor that flips the
/// sign of both joints' initial error. LO may exceed HI.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/FieldPath.h"
#include "tune/ScenarioSet.h"

namespace sa {

/// One field of a factor, from lo (factor at 0) to hi (at 1).
struct FieldSegment {
    ScenarioField field;
    double lo = 0.0, hi = 0.0;
    /// The field's value at u (0 gives lo, 1 gives hi; u outside [0, 1] goes beyond them).
    [[nodiscard]] double at(double u) const { return lo + u * (hi - lo); }
};

/// One side of the box.
struct EnvelopeFactor {
    std::vector<FieldSegment> fields;
};

/// The box.
struct Envelope {
    std::vector<EnvelopeFactor> factors;
    /// The envelope in its syntax, which parseEnvelope reads back to the same box.
    [[nodiscard]] std::string text() const;
    /// The scenario change at unit coordinates u (one per factor).
    [[nodiscard]] SetPoint at(const std::vector<double>& u) const;
};

/// Parses an envelope; nullopt and *error naming the wrong part (an unknown or
/// non-numeric field, a value out of the field's range, a field in two factors, no factor,
/// more than 8 factors).
std::optional<Envelope> parseEnvelope(std::string_view text, std::string* error);

/// The default envelope around base:
/// - uncertainty.percent over ±|base's| (±10 when it is 0);
/// - the initial error of both signs: each joint's q(0) from the reference's q_d(0)
///   minus base's error to q_d(0) plus it (no factor when base starts on the reference);
/// - disturbance.amplitude from 0 to twice base's (0 to 1 when it is 0);
/// - when base has any (sensor.noise, actuator.timeConstant, friction.viscous,
///   friction.coulomb, event.payload), those imperfections together from half to one and
///   a half times base's.
[[nodiscard]] Envelope defaultEnvelope(const Scenario& base);

/// The 2ᵏ corners (the first factor slowest) and then the centre: the training set.
[[nodiscard]] std::vector<SetPoint> envelopeCorners(const Envelope& e);

/// n points drawn uniformly inside the box (each factor's u in [0, 1]), seeded.
[[nodiscard]] std::vector<SetPoint> drawInside(const Envelope& e, std::size_t n,
                                               std::uint64_t seed);

/// n points outside the box, seeded: each factor's u drawn from [−½, 0) ∪ (1, 1½] (the
/// box widened by half its width on either side, less the box itself), each value then
/// clamped into its field's range (disturbance.amplitude stops at 0, for instance).
[[nodiscard]] std::vector<SetPoint> drawOutside(const Envelope& e, std::size_t n,
                                                std::uint64_t seed);

}  // namespace sa
