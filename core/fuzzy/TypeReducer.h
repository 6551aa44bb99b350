#pragma once
/// @file TypeReducer.h
/// Type reduction of an interval type-2 rule base's output (paper, section II).

#include <span>
#include <string_view>

#include "params/EnumNames.h"

namespace sa {

/// The type reducers on offer (docs/model.md §3).
enum class TypeReducerKind {
    Paper,         ///< eq. (1)–(2): lower firings with w_l, upper firings with w_r
    KarnikMendel,  ///< exact centre-of-sets interval, iterative KM
    EnhancedKM,    ///< exact interval, Wu & Mendel 2009
    Eiasc,         ///< exact interval, enhanced iterative algorithm with stop condition
    NieTan,        ///< closed form: mean of lower and upper firings as type-1 weights
    Type1,         ///< upper firings only: the type-1 system of the upper membership functions
};

/// The names of the type reducers in scenario files and on the command line.
inline constexpr auto kTypeReducerNames = enumNames<TypeReducerKind>({
    {TypeReducerKind::Paper, "paper", "The paper's, eqs. (1)–(2)"},
    {TypeReducerKind::KarnikMendel, "km", "Karnik–Mendel"},
    {TypeReducerKind::EnhancedKM, "ekm", "Enhanced Karnik–Mendel"},
    {TypeReducerKind::Eiasc, "eiasc", "EIASC"},
    {TypeReducerKind::NieTan, "nie-tan", "Nie–Tan"},
    {TypeReducerKind::Type1, "type1", "Type-1, upper memberships"},
});

std::string_view toString(TypeReducerKind k);
/// Parses a name of kTypeReducerNames; returns false otherwise.
bool parseTypeReducer(std::string_view s, TypeReducerKind& out);

/// The type-reduced interval [y_l, y_r].
struct Interval {
    double l = 0.0;
    double r = 0.0;
    bool fired = true;  ///< false when no rule fired: then l = r = 0 by definition
    [[nodiscard]] double mid() const { return 0.5 * (l + r); }  ///< eq. (2)
};

/// Reduces rules with consequent intervals [yl_i, yr_i] and firing intervals
/// [lower_i, upper_i] (0 ≤ lower_i ≤ upper_i) to [y_l, y_r]. The spans have equal length.
/// For the exact reducers (KM, EKM, EIASC) the result is the interval of
/// Σ y_i f_i / Σ f_i over all f_i ∈ [lower_i, upper_i]. Nie–Tan, Type1 and,
/// when every lower firing is zero, the paper's y_l give a degenerate or
/// fallback result documented in TypeReducer.cpp.
Interval typeReduce(TypeReducerKind kind, std::span<const double> yl, std::span<const double> yr,
                    std::span<const double> lower, std::span<const double> upper);

/// The crisp output: the midpoint of the interval (eq. 2); Nie–Tan's and Type1's value directly.
double defuzzify(TypeReducerKind kind, std::span<const double> yl, std::span<const double> yr,
                 std::span<const double> lower, std::span<const double> upper);

/// For the reducers whose crisp output is linear in crisp consequents (yl = yr = y): the
/// paper's eq. (1)–(2), Nie–Tan and Type1. Writes weights w (lower.size() of them) with
/// defuzzify(kind, y, y, lower, upper) = Σ w_i y_i for every y, up to rounding, so a rule
/// base fired once serves every output; all zero when no rule fires. Returns false and
/// leaves w alone for KM, EKM and EIASC, whose switch points depend on y.
bool linearWeights(TypeReducerKind kind, std::span<const double> lower,
                   std::span<const double> upper, std::span<double> w);

}  // namespace sa
