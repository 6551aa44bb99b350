#include "control/ControlParams.h"

#include <array>
#include <sstream>

namespace sa {

namespace {

constexpr std::array<std::string_view, 3> kSwitchingNames{"sign", "sat", "tanh"};

std::string number(double v) {
    std::ostringstream os;
    os.precision(10);
    os << v;
    return os.str();
}

}  // namespace

std::span<const Field<ControllerChoice>> ControllerChoice::fields() {
    static const std::array<Field<ControllerChoice>, 1> table{{
        field<&ControllerChoice::boundaryLayer>(
            {"boundaryLayer",
             "φ",
             "rad",
             {0.0, 2.0, true, false},
             "boundary layer of sat and tanh (and fsmc's fuzzy switching), given as the band of "
             "position error it allows: each law uses its own S at e = φ, ė = 0 as the layer "
             "width (φ + k₁φ^α for nftsmc, λφ for smc and fsmc, bφ^γ for tsmc, φ for ntsmc), so "
             "every law gets the same band; replaces sign(S) of eq. (18)"}),
    }};
    return table;
}

std::span<const ChoiceField<ControllerChoice>> ControllerChoice::choices() {
    static const std::array<ChoiceField<ControllerChoice>, 2> table{{
        {"kind", "the control law", controllerNames(),
         [](const ControllerChoice& c) { return toString(c.kind); },
         [](ControllerChoice& c, std::string_view s) { return parseController(s, c.kind); }},
        {"switching",
         "the switching function in place of sign(S) of eq. (18): sign chatters, sat and tanh "
         "trade a small residual error inside the boundary layer φ for a smooth torque",
         kSwitchingNames, [](const ControllerChoice& c) { return toString(c.switching); },
         [](ControllerChoice& c, std::string_view s) { return parseSwitching(s, c.switching); }},
    }};
    return table;
}

std::span<const Field<ReachingParams>> ReachingParams::fields() {
    static const std::array<Field<ReachingParams>, 5> table{{
        field<&ReachingParams::k01>(
            {"k01",
             "k₀₁",
             "1/s² or 1/s",
             {0.0, 1000.0, true, false},
             "linear reaching gain of eq. (18), positive for V̇ < 0 in eq. (20); per unit of the "
             "sliding variable (1/s² for nftsmc/ntsmc, 1/s for smc/fsmc/tsmc)"}),
        field<&ReachingParams::k02>(
            {"k02",
             "k₀₂",
             "rad/s²",
             {0.0, 1000.0, true, false},
             "constant reaching gain of eq. (18) on top of the uncertainty bound; positive for "
             "finite-time reaching, eqs. (21)–(23)"}),
        field<&ReachingParams::a0>(
            {"a0",
             "a₀",
             "rad/s²",
             {0.0, 1000.0},
             "constant part of the bound |D| ≤ a₀ + a₁‖q‖ + a₂‖q̇‖² on the lumped uncertainty, "
             "eq. (8)"}),
        field<&ReachingParams::a1>(
            {"a1", "a₁", "1/s²", {0.0, 1000.0}, "position part of the uncertainty bound, eq. (8)"}),
        field<&ReachingParams::a2>({"a2",
                                    "a₂",
                                    "1/rad",
                                    {0.0, 1000.0},
                                    "velocity part of the uncertainty bound, eq. (8)"}),
    }};
    return table;
}

std::span<const Field<NftsmcParams>> NftsmcParams::fields() {
    static const std::array<Field<NftsmcParams>, 4> table{{
        field<&NftsmcParams::k1>(
            {"k1",
             "k₁",
             "rad^(1−α)",
             {0.0, 100.0, true, false},
             "weight of the fast term k₁|e|^α sign(e) of the surface, eq. (9)"}),
        field<&NftsmcParams::k2>(
            {"k2",
             "k₂",
             "s^β·rad^(1−β)",
             {0.0, 100.0, true, false},
             "weight of the terminal term k₂|ė|^β sign(ė) of the surface, eq. (9)"}),
        field<&NftsmcParams::alpha>({"alpha",
                                     "α",
                                     "",
                                     {1.0, 10.0, true, false},
                                     "exponent of the fast term, α > β, eq. (9)"}),
        field<&NftsmcParams::beta>({"beta",
                                    "β",
                                    "",
                                    {1.0, 2.0, true, true},
                                    "exponent of the terminal term, 1 < β < 2, eq. (9)"}),
    }};
    return table;
}

void NftsmcParams::check(std::string_view section) const {
    if (!(alpha > beta)) {
        const std::string name = qualified(section, "alpha");
        std::string msg = name;
        msg += " = ";
        msg += number(alpha);
        msg += ": must be greater than beta = ";
        msg += number(beta);
        throw ValidationError(name, msg);
    }
}

std::span<const Field<LinearSurfaceParams>> LinearSurfaceParams::fields() {
    static const std::array<Field<LinearSurfaceParams>, 1> table{{
        field<&LinearSurfaceParams::lambda>(
            {"lambda",
             "λ",
             "1/s",
             {0.0, 1000.0, true, false},
             "slope of the linear surface s = ė + λe of smc and fsmc; on the surface e decays "
             "as exp(−λt)"}),
    }};
    return table;
}

std::span<const Field<TsmcParams>> TsmcParams::fields() {
    static const std::array<Field<TsmcParams>, 3> table{{
        field<&TsmcParams::b>({"b",
                               "b",
                               "rad^(1−γ)/s",
                               {0.0, 1000.0, true, false},
                               "weight of the terminal surface s = ė + b|e|^γ sign(e)"}),
        field<&TsmcParams::gamma>({"gamma",
                                   "γ",
                                   "",
                                   {0.0, 1.0, true, true},
                                   "exponent of the terminal surface, 0 < γ < 1 (γ = q/p, e.g. "
                                   "3/5)"}),
        field<&TsmcParams::maxSingular>(
            {"maxSingular",
             "",
             "rad^(γ−1)",
             {1.0, 1.0e6},
             "cap on |e|^(γ−1) in the equivalent control: the term b γ |e|^(γ−1) ė is singular "
             "at e = 0, ė ≠ 0, the weakness the nonsingular surfaces remove"}),
    }};
    return table;
}

std::span<const Field<NtsmcParams>> NtsmcParams::fields() {
    static const std::array<Field<NtsmcParams>, 2> table{{
        field<&NtsmcParams::b>(
            {"b",
             "b",
             "(rad/s)^(p/q)/rad",
             {0.0, 1000.0, true, false},
             "weight of the surface s = e + (1/b)|ė|^(p/q) sign(ė); β in Feng, Yu, "
             "Man 2002"}),
        field<&NtsmcParams::pq>({"pq",
                                 "p/q",
                                 "",
                                 {1.0, 2.0, true, true},
                                 "exponent of the surface, 1 < p/q < 2 (odd p, q, e.g. 5/3)"}),
    }};
    return table;
}

std::span<const Field<CtcParams>> CtcParams::fields() {
    static const std::array<Field<CtcParams>, 2> table{{
        field<&CtcParams::kp>({"kp",
                               "k_p",
                               "1/s²",
                               {0.0, 1.0e4, true, false},
                               "position gain of ë = −k_d ė − k_p e"}),
        field<&CtcParams::kd>(
            {"kd", "k_d", "1/s", {0.0, 1.0e3, true, false}, "velocity gain of ë = −k_d ė − k_p e"}),
    }};
    return table;
}

}  // namespace sa
