#pragma once
/// @file ControlParams.h
/// Every controller gain, grouped by the term it belongs to. Controllers that
/// share a term share its values, so a comparison is fair by construction.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <type_traits>

#include "control/SwitchingFunction.h"
#include "params/Param.h"

namespace sa {

/// The controllers on offer, in the order of the registry's table (ControllerRegistry.cpp,
/// checked when it compiles).
enum class ControllerKind {
    NftsmcT2,  ///< "nftsmc-t2": the paper's, eqs. (9), (12), (18) on the type-2 fuzzy nominal model
    Nftsmc,    ///< "nftsmc": the same law on the exact nominal model
    Fsmc,      ///< "fsmc": adaptive model-free fuzzy SMC (Hamzaoui et al. 2004, paper's ref. [2])
    Tsmc,      ///< "tsmc": terminal SMC, s = ė + b|e|^γ sign(e)
    Ntsmc,     ///< "ntsmc": nonsingular TSMC (Feng, Yu, Man 2002)
    Smc,       ///< "smc": classic SMC with a boundary layer (Slotine & Li)
    Ctc,       ///< "ctc": computed-torque PD
    Sta,       ///< "sta": super-twisting algorithm on a linear surface (Levant 1993)
};

/// Which controller runs, and the switching function every sliding-mode law uses.
struct ControllerChoice {
    ControllerKind kind = ControllerKind::NftsmcT2;
    SwitchingKind switching = SwitchingKind::Saturation;
    /// φ, rad: the band of position error the boundary layer of sat and tanh (and fsmc's
    /// fuzzy switching) allows. Each law turns it into a width in its own S, the value of
    /// S at e = φ, ė = 0, so that the comparison gives every law the same band.
    double boundaryLayer = 0.01;

    static std::span<const Field<ControllerChoice>> fields();
    static std::span<const ChoiceField<ControllerChoice>> choices();
    void check(std::string_view) const {}
    /// True when the field or choice `name` has an effect with the law: the switching
    /// function for a law with a reaching law other than fsmc (its own fuzzy one), φ for those
    /// unless the function is sign, and for fsmc; the window hides the ones that have none.
    [[nodiscard]] bool uses(std::string_view name) const;

    bool operator==(const ControllerChoice&) const = default;
};

/// The reaching law shared by every sliding-mode controller (eq. 18):
/// Γs = −M̂ [k01 S + (k02 + a0 + a1‖q‖ + a2‖q̇‖²) sw(S)].
/// The defaults bound the measured lumped uncertainty D of the paper's case (masses
/// × 1.1 plus Γext) with a margin of about two: max |Dᵢ| / bound ≈ 0.4–0.6.
struct ReachingParams {
    double k01 = 5.0;  ///< linear reaching gain k₀₁ (eq. 18)
    double k02 = 0.5;  ///< constant reaching gain k₀₂ (eq. 18)
    double a0 = 2.0;   ///< uncertainty bound a₀ (eq. 8)
    double a1 = 0.5;   ///< uncertainty bound a₁, per rad (eq. 8)
    double a2 = 0.2;   ///< uncertainty bound a₂, per (rad/s)² (eq. 8)

    static std::span<const Field<ReachingParams>> fields();
    static std::span<const ChoiceField<ReachingParams>> choices() { return {}; }
    void check(std::string_view) const {}

    bool operator==(const ReachingParams&) const = default;
};

/// The paper's surface (9): S = e + k1|e|^α sign(e) + k2|ė|^β sign(ė), 1 < β < 2, α > β.
///
/// Surface gains of all laws are matched on one figure: on the surface, the time to
/// bring |e| from 0.2 rad (the paper's initial error) to 0.002 rad is ln(100)/λ =
/// 0.92 s for λ = 5 /s; k2 here, b of tsmc and ntsmc and ω = √kp = kd/2 of ctc are
/// chosen to give the same time (checked by test_closed_loop).
struct NftsmcParams {
    double k1 = 2.0;     ///< k₁ (eq. 9)
    double k2 = 0.6;     ///< k₂ (eq. 9)
    double alpha = 2.0;  ///< α (eq. 9)
    double beta = 1.5;   ///< β (eq. 9)

    static std::span<const Field<NftsmcParams>> fields();
    static std::span<const ChoiceField<NftsmcParams>> choices() { return {}; }
    /// α > β
    void check(std::string_view section) const;

    bool operator==(const NftsmcParams&) const = default;
};

/// The linear surface s = ė + λ e of smc and fsmc.
struct LinearSurfaceParams {
    double lambda = 5.0;  ///< 1/s

    static std::span<const Field<LinearSurfaceParams>> fields();
    static std::span<const ChoiceField<LinearSurfaceParams>> choices() { return {}; }
    void check(std::string_view) const {}

    bool operator==(const LinearSurfaceParams&) const = default;
};

/// Terminal surface s = ė + b |e|^γ sign(e), 0 < γ < 1.
struct TsmcParams {
    double b = 1.2;             ///< rad^(1−γ)/s
    double gamma = 0.6;         ///< γ = q/p, e.g. 3/5
    double maxSingular = 50.0;  ///< cap on |e|^(γ−1) so the singular term stays finite, 1/rad^(1−γ)

    static std::span<const Field<TsmcParams>> fields();
    static std::span<const ChoiceField<TsmcParams>> choices() { return {}; }
    void check(std::string_view) const {}

    bool operator==(const TsmcParams&) const = default;
};

/// Nonsingular terminal surface s = e + (1/b) |ė|^(p/q) sign(ė), 1 < p/q < 2.
struct NtsmcParams {
    double b = 1.35;        ///< (rad/s)^(p/q)/rad
    double pq = 5.0 / 3.0;  ///< p/q, odd p and q as in Feng, Yu, Man

    static std::span<const Field<NtsmcParams>> fields();
    static std::span<const ChoiceField<NtsmcParams>> choices() { return {}; }
    void check(std::string_view) const {}

    bool operator==(const NtsmcParams&) const = default;
};

/// Computed torque Γ = M0 (q̈d − kd ė − kp e) + C0 q̇ + G0.
struct CtcParams {
    double kp = 52.0;  ///< 1/s²; ω² with ω = 7.2 /s, critically damped
    double kd = 14.4;  ///< 1/s; 2ω

    static std::span<const Field<CtcParams>> fields();
    static std::span<const ChoiceField<CtcParams>> choices() { return {}; }
    void check(std::string_view) const {}

    bool operator==(const CtcParams&) const = default;
};

/// The super-twisting law (Levant 1993) on the linear surface s = ė + λe:
/// u = −k₁|s|^½ sign(s) + v, v̇ = −k₂ sign(s), with k₁ = c₁√L and k₂ = c₂L from the bound
/// L on the derivative of the perturbation of ṡ (docs/model.md §6).
struct StaParams {
    double L = 10.0;  ///< bound on |Ḋ|, rad/s³
    double c1 = 3.0;  ///< k₁ = c₁√L
    double c2 = 3.0;  ///< k₂ = c₂L

    static std::span<const Field<StaParams>> fields();
    static std::span<const ChoiceField<StaParams>> choices() { return {}; }
    /// The quadratic Lyapunov function of docs/model.md §6 must certify finite time.
    void check(std::string_view section) const;

    [[nodiscard]] double k1() const;  ///< c₁√L, (rad/s)^½/s
    [[nodiscard]] double k2() const;  ///< c₂L, rad/s³

    bool operator==(const StaParams&) const = default;
};

/// The adaptive, model-free fuzzy SMC (docs/model.md §7): per joint, ë = f + g u with
/// f̂ = θ_fᵀξ(q), ĝ = θ_gᵀξ(q) on 25 fuzzy basis functions, adapted by Lyapunov laws with
/// projection, and a fuzzy switching term with an adaptive gain K̂.
struct FsmcParams {
    double gammaF = 500.0;  ///< adaptation rate of θ_f, 1/s³ per (rad/s)
    double gammaG = 0.5;    ///< adaptation rate of θ_g
    double gammaK = 20.0;   ///< adaptation rate of K̂
    double fMax = 50.0;     ///< projection bound |θ_f| ≤ fMax, rad/s²
    double gMin = 0.2;      ///< projection bound θ_g ≥ gMin, rad/s² per N·m
    double gMax = 5.0;      ///< projection bound θ_g ≤ gMax, rad/s² per N·m
    double g0 = 1.0;        ///< initial θ_g (θ_f starts at 0, K̂ at 0), rad/s² per N·m
    double kMax = 20.0;     ///< projection bound 0 ≤ K̂ ≤ kMax, rad/s²

    static std::span<const Field<FsmcParams>> fields();
    static std::span<const ChoiceField<FsmcParams>> choices() { return {}; }
    /// No cross-field rule: gMin ≤ 1 ≤ gMax by their ranges, and g0 is projected.
    void check(std::string_view) const {}

    bool operator==(const FsmcParams&) const = default;
};

/// The gains of a law registered at run time (ExternalLaws.h), in the order its
/// registration names them. Not a section of the files: the module that registers the
/// law fills it for each run.
struct ExternalGains {
    static constexpr std::size_t kMax = 8;
    std::array<double, kMax> values{};

    bool operator==(const ExternalGains&) const = default;
};

/// All gains of all controllers: the part of a scenario a controller reads, and
/// what the window changes live.
struct ControlParams {
    ControllerChoice controller;
    ReachingParams reaching;
    NftsmcParams nftsmc;
    LinearSurfaceParams linear;
    TsmcParams tsmc;
    NtsmcParams ntsmc;
    CtcParams ctc;
    StaParams sta;
    FsmcParams fsmc;
    ExternalGains external;  ///< an external law's gains; zero for a built-in law

    bool operator==(const ControlParams&) const = default;
};

/// One section of ControlParams: its member, its key in the files and a title for people.
template <auto Member>
struct ControlSection {
    static constexpr auto member = Member;
    std::string_view name;
    std::string_view title;
};

/// Calls fn(section) with the ControlSection of every member of ControlParams, in file
/// order: the control part of visitSections (sim/Scenario.h), so a law's new section is
/// one line here, beside its member.
template <class Fn>
constexpr void visitControlSections(Fn&& fn) {
    using C = ControlParams;
    fn(ControlSection<&C::controller>{"controller", "Controller"});
    fn(ControlSection<&C::reaching>{"reaching", "Reaching law (eq. 18)"});
    fn(ControlSection<&C::nftsmc>{"nftsmc", "NFTSMC surface (eq. 9)"});
    fn(ControlSection<&C::linear>{"linear", "Linear surface"});
    fn(ControlSection<&C::tsmc>{"tsmc", "Terminal surface (TSMC)"});
    fn(ControlSection<&C::ntsmc>{"ntsmc", "Nonsingular terminal surface (NTSMC)"});
    fn(ControlSection<&C::ctc>{"ctc", "Computed torque"});
    fn(ControlSection<&C::sta>{"sta", "Super-twisting (STA)"});
    fn(ControlSection<&C::fsmc>{"fsmc", "Adaptive fuzzy SMC (model-free)"});
}

/// A set of sections of ControlParams, one bit per section in visitControlSections'
/// order: which gains a law reads, held by member, not by name.
struct ControlSections {
    std::uint32_t bits = 0;

    /// True when every section of s is in the set (and s is not empty).
    [[nodiscard]] constexpr bool has(ControlSections s) const {
        return s.bits != 0 && (bits & s.bits) == s.bits;
    }
    [[nodiscard]] constexpr bool empty() const { return bits == 0; }
    constexpr ControlSections operator|(ControlSections o) const { return {bits | o.bits}; }
    bool operator==(const ControlSections&) const = default;
};

namespace detail {
template <auto A, auto B>
constexpr bool sameMember() {
    if constexpr (std::is_same_v<std::remove_cv_t<decltype(A)>, std::remove_cv_t<decltype(B)>>)
        return A == B;
    else
        return false;
}
}  // namespace detail

/// The set of the sections whose members are Members..., e.g.
/// sectionsOf<&ControlParams::reaching, &ControlParams::nftsmc>().
template <auto... Members>
constexpr ControlSections sectionsOf() {
    ControlSections out;
    std::uint32_t bit = 1;
    visitControlSections([&](auto section) {
        if ((detail::sameMember<decltype(section)::member, Members>() || ...)) out.bits |= bit;
        bit <<= 1;
    });
    return out;
}

/// One gain of ControlParams by member: its section's bit and the field's member, which
/// its table row carries (Field::member). What `slidingarm tune` searches.
struct ControlGain {
    ControlSections section{};
    const void* member = nullptr;  ///< &memberTag<FieldMember>
};

/// The gain FieldMember (e.g. &NftsmcParams::k1) in the section of ControlParams that
/// holds its struct.
template <auto FieldMember>
constexpr ControlGain gainOf() {
    using T = typename detail::MemberOf<decltype(FieldMember)>::Struct;
    ControlGain out{.section = {}, .member = &memberTag<FieldMember>};
    std::uint32_t bit = 1;
    visitControlSections([&](auto section) {
        using Member = std::remove_cv_t<decltype(decltype(section)::member)>;
        if (std::is_same_v<typename detail::MemberOf<Member>::Type, T>) out.section.bits |= bit;
        bit <<= 1;
    });
    return out;
}

}  // namespace sa
