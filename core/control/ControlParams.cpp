#include "control/ControlParams.h"

#include <array>

#include "control/ControllerRegistry.h"
#include "control/SuperTwisting.h"
#include "params/Number.h"

namespace sa {

std::span<const Field<ControllerChoice>> ControllerChoice::fields() {
    static const std::array<Field<ControllerChoice>, 1> table{{
        field<&ControllerChoice::boundaryLayer>(
            {.name = "boundaryLayer",
             .symbol = "φ",
             .label = "boundary layer",
             .unit = "rad",
             .range = {.min = 0.0, .max = 2.0, .minOpen = true},
             .doc = "boundary layer of sat and tanh (and fsmc's fuzzy switching), given as the "
                    "band of position error it allows: each law uses its own S at e = φ, ė = 0 as "
                    "the layer width (φ + k₁φ^α for nftsmc, λφ for smc and fsmc, bφ^γ for tsmc, φ "
                    "for ntsmc), so every law gets the same band; replaces sign(S) of eq. (18)"}),
    }};
    return table;
}

std::span<const ChoiceField<ControllerChoice>> ControllerChoice::choices() {
    static const std::array<ChoiceField<ControllerChoice>, 2> table{{
        {"kind", "the control law", controllerNames(),
         [](const ControllerChoice& c) { return toString(c.kind); },
         [](ControllerChoice& c, std::string_view s) { return parseController(s, c.kind); }, false,
         "control law", controllerTitles()},
        {"switching",
         "the switching function in place of sign(S) of eq. (18): sign chatters, sat and tanh "
         "trade a small residual error inside the boundary layer φ for a smooth torque, fuzzy "
         "is the three-rule type-1 fuzzy function N/Z/P → −1/0/+1 over the same layer "
         "(Hamzaoui et al. 2004)",
         kSwitchingNames.names(), [](const ControllerChoice& c) { return toString(c.switching); },
         [](ControllerChoice& c, std::string_view s) { return parseSwitching(s, c.switching); },
         false, "switching function", kSwitchingNames.titles()},
    }};
    return table;
}

bool ControllerChoice::uses(std::string_view name) const {
    if (name != "switching" && name != "boundaryLayer") return true;
    if (!controllerEntry(kind).reads(sectionsOf<&ControlParams::reaching>())) return false;
    // fsmc switches by its own fuzzy function over the layer, whatever `switching` says;
    // sign(S) has no layer.
    if (kind == ControllerKind::Fsmc) return name == "boundaryLayer";
    return name == "switching" || switching != SwitchingKind::Sign;
}

std::span<const Field<ReachingParams>> ReachingParams::fields() {
    static const std::array<Field<ReachingParams>, 5> table{{
        field<&ReachingParams::k01>(
            {.name = "k01",
             .symbol = "k₀₁",
             .label = "linear gain",
             .unit = "1/s² or 1/s",
             .range = {.min = 0.0, .max = 1000.0, .minOpen = true},
             .doc = "linear reaching gain of eq. (18), positive for V̇ < 0 in eq. (20); per unit of "
                    "the sliding variable (1/s² for nftsmc/ntsmc, 1/s for smc/fsmc/tsmc)"}),
        field<&ReachingParams::k02>(
            {.name = "k02",
             .symbol = "k₀₂",
             .label = "constant gain",
             .unit = "rad/s²",
             .range = {.min = 0.0, .max = 1000.0, .minOpen = true},
             .doc = "constant reaching gain of eq. (18) on top of the uncertainty bound; positive "
                    "for finite-time reaching, eqs. (21)–(23)"}),
        field<&ReachingParams::a0>({.name = "a0",
                                    .symbol = "a₀",
                                    .label = "constant bound",
                                    .unit = "rad/s²",
                                    .range = {.min = 0.0, .max = 1000.0},
                                    .doc = "constant part of the bound |D| ≤ a₀ + a₁‖q‖ + a₂‖q̇‖² "
                                           "on the lumped uncertainty, eq. (8)"}),
        field<&ReachingParams::a1>({.name = "a1",
                                    .symbol = "a₁",
                                    .label = "position bound",
                                    .unit = "1/s²",
                                    .range = {.min = 0.0, .max = 1000.0},
                                    .doc = "position part of the uncertainty bound, eq. (8)"}),
        field<&ReachingParams::a2>({.name = "a2",
                                    .symbol = "a₂",
                                    .label = "velocity bound",
                                    .unit = "1/rad",
                                    .range = {.min = 0.0, .max = 1000.0},
                                    .doc = "velocity part of the uncertainty bound, eq. (8)"}),
    }};
    return table;
}

std::span<const Field<NftsmcParams>> NftsmcParams::fields() {
    static const std::array<Field<NftsmcParams>, 4> table{{
        field<&NftsmcParams::k1>(
            {.name = "k1",
             .symbol = "k₁",
             .label = "fast weight",
             .unit = "rad^(1−α)",
             .range = {.min = 0.0, .max = 100.0, .minOpen = true},
             .doc = "weight of the fast term k₁|e|^α sign(e) of the surface, eq. (9)"}),
        field<&NftsmcParams::k2>(
            {.name = "k2",
             .symbol = "k₂",
             .label = "terminal weight",
             .unit = "s^β·rad^(1−β)",
             .range = {.min = 0.0, .max = 100.0, .minOpen = true},
             .doc = "weight of the terminal term k₂|ė|^β sign(ė) of the surface, eq. (9)"}),
        field<&NftsmcParams::alpha>({.name = "alpha",
                                     .symbol = "α",
                                     .label = "fast exponent",
                                     .range = {.min = 1.0, .max = 10.0, .minOpen = true},
                                     .doc = "exponent of the fast term, α > β, eq. (9)"}),
        field<&NftsmcParams::beta>(
            {.name = "beta",
             .symbol = "β",
             .label = "terminal exponent",
             .range = {.min = 1.0, .max = 2.0, .minOpen = true, .maxOpen = true},
             .doc = "exponent of the terminal term, 1 < β < 2, eq. (9)"}),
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
            {.name = "lambda",
             .symbol = "λ",
             .label = "surface slope",
             .unit = "1/s",
             .range = {.min = 0.0, .max = 1000.0, .minOpen = true},
             .doc = "slope of the linear surface s = ė + λe of smc and fsmc; on the surface e "
                    "decays as exp(−λt)"}),
    }};
    return table;
}

std::span<const Field<TsmcParams>> TsmcParams::fields() {
    static const std::array<Field<TsmcParams>, 3> table{{
        field<&TsmcParams::b>({.name = "b",
                               .symbol = "b",
                               .label = "surface weight",
                               .unit = "rad^(1−γ)/s",
                               .range = {.min = 0.0, .max = 1000.0, .minOpen = true},
                               .doc = "weight of the terminal surface s = ė + b|e|^γ sign(e)"}),
        field<&TsmcParams::gamma>(
            {.name = "gamma",
             .symbol = "γ",
             .label = "terminal exponent",
             .range = {.min = 0.0, .max = 1.0, .minOpen = true, .maxOpen = true},
             .doc = "exponent of the terminal surface, 0 < γ < 1 (γ = q/p, e.g. 3/5)"}),
        field<&TsmcParams::maxSingular>(
            {.name = "maxSingular",
             .label = "singular-term cap",
             .unit = "rad^(γ−1)",
             .range = {.min = 1.0, .max = 1.0e6},
             .doc = "cap on |e|^(γ−1) in the equivalent control: the term b γ |e|^(γ−1) ė is "
                    "singular at e = 0, ė ≠ 0, the weakness the nonsingular surfaces remove"}),
    }};
    return table;
}

std::span<const Field<NtsmcParams>> NtsmcParams::fields() {
    static const std::array<Field<NtsmcParams>, 2> table{{
        field<&NtsmcParams::b>(
            {.name = "b",
             .symbol = "b",
             .label = "surface weight",
             .unit = "(rad/s)^(p/q)/rad",
             .range = {.min = 0.0, .max = 1000.0, .minOpen = true},
             .doc =
                 "weight of the surface s = e + (1/b)|ė|^(p/q) sign(ė); β in Feng, Yu, Man 2002"}),
        field<&NtsmcParams::pq>(
            {.name = "pq",
             .symbol = "p/q",
             .label = "surface exponent",
             .range = {.min = 1.0, .max = 2.0, .minOpen = true, .maxOpen = true},
             .doc = "exponent of the surface, 1 < p/q < 2 (odd p, q, e.g. 5/3)"}),
    }};
    return table;
}

std::span<const Field<CtcParams>> CtcParams::fields() {
    static const std::array<Field<CtcParams>, 2> table{{
        field<&CtcParams::kp>({.name = "kp",
                               .symbol = "k_p",
                               .label = "position gain",
                               .unit = "1/s²",
                               .range = {.min = 0.0, .max = 1.0e4, .minOpen = true},
                               .doc = "position gain of ë = −k_d ė − k_p e"}),
        field<&CtcParams::kd>({.name = "kd",
                               .symbol = "k_d",
                               .label = "velocity gain",
                               .unit = "1/s",
                               .range = {.min = 0.0, .max = 1.0e3, .minOpen = true},
                               .doc = "velocity gain of ë = −k_d ė − k_p e"}),
    }};
    return table;
}

std::span<const Field<StaParams>> StaParams::fields() {
    static const std::array<Field<StaParams>, 3> table{{
        field<&StaParams::L>(
            {.name = "L",
             .symbol = "L",
             .label = "perturbation rate bound",
             .unit = "rad/s³",
             .range = {.min = 0.0, .max = 1.0e5, .minOpen = true},
             .doc = "bound on the derivative of the perturbation D of ṡ = u + D that the "
                    "super-twisting gains are sized for: k₁ = c₁√L, k₂ = c₂L"}),
        field<&StaParams::c1>(
            {.name = "c1",
             .symbol = "c₁",
             .label = "proportional factor",
             .range = {.min = 0.0, .max = 100.0, .minOpen = true},
             .doc = "k₁ = c₁√L, the gain on |s|^½ sign(s); with c₂ it must pass the Lyapunov "
                    "certificate of docs/model.md §6 (e.g. c₁ = c₂ = 3)"}),
        field<&StaParams::c2>(
            {.name = "c2",
             .symbol = "c₂",
             .label = "integral factor",
             .range = {.min = 0.0, .max = 100.0, .minOpen = true},
             .doc = "k₂ = c₂L, the rate of the integral v̇ = −k₂ sign(s); Levant's classic "
                    "c₁ = 1.5, c₂ = 1.1 is not certified by the quadratic function used here"}),
    }};
    return table;
}

double StaParams::k1() const {
    return c1 * std::sqrt(L);
}

double StaParams::k2() const {
    return c2 * L;
}

void StaParams::check(std::string_view section) const {
    const StaCertificate cert = staCertificate(k1(), k2(), L);
    if (cert.gamma > 0.0) return;
    const std::string name = qualified(section, "c2");
    std::string msg = name;
    msg += " = ";
    msg += number(c2);
    msg += " with c1 = ";
    msg += number(c1);
    msg +=
        ": the super-twisting Lyapunov function does not certify finite time (its "
        "derivative is not negative in every direction for |Ḋ| ≤ L); raise c1 or c2";
    throw ValidationError(name, msg);
}

std::span<const Field<FsmcParams>> FsmcParams::fields() {
    static const std::array<Field<FsmcParams>, 8> table{{
        field<&FsmcParams::gammaF>(
            {.name = "gammaF",
             .symbol = "γ_f",
             .label = "adaptation rate of f̂",
             .range = {.min = 0.0, .max = 1.0e6},
             .doc = "adaptation rate of the approximator f̂ = θ_fᵀξ: θ̇_f = γ_f s ξ (0 freezes it)"}),
        field<&FsmcParams::gammaG>(
            {.name = "gammaG",
             .symbol = "γ_g",
             .label = "adaptation rate of ĝ",
             .range = {.min = 0.0, .max = 1.0e6},
             .doc = "adaptation rate of the input gain ĝ = θ_gᵀξ: θ̇_g = γ_g s ξ u (0 freezes it)"}),
        field<&FsmcParams::gammaK>(
            {.name = "gammaK",
             .symbol = "γ_K",
             .label = "adaptation rate of K̂",
             .range = {.min = 0.0, .max = 1.0e6},
             .doc = "adaptation rate of the switching gain: K̂̇ = γ_K s w(s/φ) (0 freezes it)"}),
        field<&FsmcParams::fMax>({.name = "fMax",
                                  .symbol = "M_f",
                                  .label = "bound on θ_f",
                                  .unit = "rad/s²",
                                  .range = {.min = 0.0, .max = 1.0e6, .minOpen = true},
                                  .doc = "projection bound on every θ_f: |θ_f,j| ≤ M_f"}),
        field<&FsmcParams::gMin>(
            {.name = "gMin",
             .symbol = "g_min",
             .label = "lower bound on θ_g",
             .unit = "rad/(s²·N·m)",
             .range = {.min = 0.0, .max = 1.0, .minOpen = true},
             .doc = "projection bound θ_g,j ≥ g_min > 0, so ĝ never reaches 0 (u = …/ĝ); at "
                    "most 1, so the box [g_min, g_max] always holds the unit gain"}),
        field<&FsmcParams::gMax>({.name = "gMax",
                                  .symbol = "g_max",
                                  .label = "upper bound on θ_g",
                                  .unit = "rad/(s²·N·m)",
                                  .range = {.min = 1.0, .max = 1.0e3},
                                  .doc = "projection bound θ_g,j ≤ g_max, at least 1"}),
        field<&FsmcParams::g0>(
            {.name = "g0",
             .symbol = "g₀",
             .label = "initial θ_g",
             .unit = "rad/(s²·N·m)",
             .range = {.min = 0.0, .max = 1.0e3, .minOpen = true},
             .doc = "initial θ_g,j (θ_f starts at 0, K̂ at 0), projected into [g_min, g_max] "
                    "like every later value: the only prior the model-free law has, a unit "
                    "input gain; takes effect at the next reset",
             .needsReset = true}),
        field<&FsmcParams::kMax>({.name = "kMax",
                                  .symbol = "K_max",
                                  .label = "bound on K̂",
                                  .unit = "rad/s²",
                                  .range = {.min = 0.0, .max = 1.0e6},
                                  .doc = "projection bound 0 ≤ K̂ ≤ K_max on the switching gain"}),
    }};
    return table;
}

}  // namespace sa
