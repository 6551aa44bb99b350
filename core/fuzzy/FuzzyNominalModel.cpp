// The paper's Type-2 fuzzy nominal model (section V), built from local linear models.
//
// Derivation. The arm obeys M(q) q̈ + C(q, q̇) q̇ + G(q) = Γ (eq. 4). Rule R_ij of
// the grid covers the equilibrium point q_ij = (c_i, c_j), q̇ = 0, where c_i are
// the centres of a uniform partition of [−domain, domain] (setsPerJoint sets,
// outer ones shoulders). Linearizing eq. (4) about (q_ij, q̇ = 0, q̈ = 0):
//   - M(q) q̈: the term (∂M/∂q δq) q̈ is second order at q̈ = 0, so the inertia of
//     the local model is the constant M(q_ij) (zeroth order);
//   - C(q, q̇) q̇ is quadratic in q̇, so it vanishes to first order at rest: Ĉq̇ = 0
//     (unless exactCoriolis adds the exact nominal C0 q̇ outside the fuzzy model);
//   - G(q) ≈ G(q_ij) + ∂G/∂q(q_ij) (q − q_ij), ∂G/∂q = diag(−(m1+m2) l1 g cos q1,
//     −m2 l2 g cos q2).
// Rule R_ij: IF q1 is Ã_i AND q2 is B̃_j THEN M̂ = M(q_ij), Ĝ = G(q_ij) + ∂G/∂q(q_ij)(q − q_ij).
// Firing intervals use the product t-norm on q clamped to the domain (the
// memberships only: the local models are evaluated at the true q). Each entry
// (M11, M12, M22, G1, G2) is type reduced separately with crisp consequents
// w_l = w_r = the local model's value at q, then defuzzified (eq. 1–2 or the
// chosen reducer). M̂21 = M̂12, so M̂ is symmetric. Every reducer returns a convex
// combination of the rule values (or the mean of two), so M̂11 = M11, M̂22 = M22
// and |M̂12| ≤ m2 l1 l2 < √(M11 M22) since m1 > 0: M̂ is positive definite.
// With footprint 0 the sets are a type-1 partition of unity: at q_ij one rule
// fires fully and the model is exact there.
#include "fuzzy/FuzzyNominalModel.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace sa {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::span<const Field<FuzzyModelParams>> FuzzyModelParams::fields() {
    static const std::array<Field<FuzzyModelParams>, 4> table{{
        field<&FuzzyModelParams::setsPerJoint>(
            {.name = "setsPerJoint",
             .label = "sets per joint",
             .range = {.min = 2.0, .max = 7.0},
             .doc = "IT2 sets per joint; the rule base has setsPerJoint² rules (3 gives the "
                    "paper's nine rules, section V)"}),
        field<&FuzzyModelParams::footprint>(
            {.name = "footprint",
             .symbol = "FOU",
             .label = "footprint of uncertainty",
             .range = {.min = 0.0, .max = 0.9},
             .doc = "footprint of uncertainty: upper supports widened, lower ones narrowed by this "
                    "fraction of the spacing (Fig. 2); 0 is a type-1 model"}),
        field<&FuzzyModelParams::domain>(
            {.name = "domain",
             .label = "rule domain",
             .unit = "rad",
             .range = {.min = 0.0, .max = kPi, .minOpen = true},
             .doc = "q1, q2 range covered by the rules, [−domain, domain] (π/2 in section V)"}),
        field<&FuzzyModelParams::exactCoriolis>(
            {.name = "exactCoriolis",
             .label = "exact Coriolis term",
             .range = {.min = 0.0, .max = 1.0},
             .doc = "add the exact nominal C0 q̇ (the local linear models have none)"}),
    }};
    return table;
}

std::span<const ChoiceField<FuzzyModelParams>> FuzzyModelParams::choices() {
    static const std::array<ChoiceField<FuzzyModelParams>, 1> table{{
        {"reducer",
         "type reduction of the rule base: the paper's eq. (1)–(2), Karnik–Mendel, Enhanced KM, "
         "EIASC, Nie–Tan, or the type-1 system of the upper memberships",
         kTypeReducerNames.names(), [](const FuzzyModelParams& p) { return toString(p.reducer); },
         [](FuzzyModelParams& p, std::string_view s) { return parseTypeReducer(s, p.reducer); },
         false, "type reducer", kTypeReducerNames.titles()},
    }};
    return table;
}

namespace {
GridRuleBase makeRules(const FuzzyModelParams& p) {
    validate(p, "fuzzy");  // before the sizes are used: buffers hold at most kMaxFuzzyRules
    auto sets = uniformPartition(-p.domain, p.domain, p.setsPerJoint, p.footprint);
    return GridRuleBase(sets, sets);
}
}  // namespace

FuzzyNominalModel::FuzzyNominalModel(const ArmParams& nominal, const FuzzyModelParams& params)
    : nominal_(nominal), params_(params), rules_(makeRules(params)), exact_(nominal) {
    const ArmParams& a = nominal_;
    for (const It2Set& si : rules_.setsA()) {
        for (const It2Set& sj : rules_.setsB()) {
            const Vec2 qi(si.upper.peak, sj.upper.peak);
            equilibria_.push_back(qi);
            const Mat2 M = exact_.inertia(qi);
            Mat2 dG = Mat2::Zero();  // G1 depends on q1 only, G2 on q2 only
            dG(0, 0) = -(a.m1 + a.m2) * a.l1 * a.g * std::cos(qi(0));
            dG(1, 1) = -a.m2 * a.l2 * a.g * std::cos(qi(1));
            local_.push_back(LocalModel{M(0, 0), M(0, 1), M(1, 1), exact_.gravity(qi), dG});
            const std::size_t k = local_.size() - 1;
            const Vec2 g0 = local_[k].g0;
            lines_.m12[k] = M(0, 1);
            lines_.g1Offset[k] = g0(0) - dG(0, 0) * qi(0);
            lines_.g1Slope[k] = dG(0, 0);
            lines_.g2Offset[k] = g0(1) - dG(1, 1) * qi(1);
            lines_.g2Slope[k] = dG(1, 1);
        }
    }
}

void FuzzyNominalModel::fireInto(const Vec2& q, std::span<double> lower,
                                 std::span<double> upper) const {
    const double d = params_.domain;
    rules_.fire(std::clamp(q(0), -d, d), std::clamp(q(1), -d, d), lower, upper);
}

void FuzzyNominalModel::firings(const Vec2& q, std::vector<Firing>& out) const {
    const double d = params_.domain;
    rules_.fire(std::clamp(q(0), -d, d), std::clamp(q(1), -d, d), out);
}

// Inside the domain the shoulders and the overlapping upper supports make at
// least one rule fire at every clamped q, so the reducers never report "no rule".
Mat2 FuzzyNominalModel::inertia(const Vec2& q) const {
    const std::size_t n = local_.size();
    std::array<double, kMaxFuzzyRules> lo, up, m11, m12, m22;
    fireInto(q, lo, up);
    for (std::size_t i = 0; i < n; ++i) {
        m11[i] = local_[i].m11;
        m12[i] = local_[i].m12;
        m22[i] = local_[i].m22;
    }
    const auto L = std::span<const double>(lo.data(), n);
    const auto U = std::span<const double>(up.data(), n);
    const auto blend = [&](const std::array<double, kMaxFuzzyRules>& y) {
        const auto Y = std::span<const double>(y.data(), n);
        return defuzzify(params_.reducer, Y, Y, L, U);
    };
    const double b12 = blend(m12);
    Mat2 M;
    M << blend(m11), b12, b12, blend(m22);
    return M;
}

Vec2 FuzzyNominalModel::gravity(const Vec2& q) const {
    const std::size_t n = local_.size();
    std::array<double, kMaxFuzzyRules> lo, up, g1, g2;
    fireInto(q, lo, up);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 g = local_[i].g0 + local_[i].dG * (q - equilibria_[i]);
        g1[i] = g(0);
        g2[i] = g(1);
    }
    const auto L = std::span<const double>(lo.data(), n);
    const auto U = std::span<const double>(up.data(), n);
    const auto G1 = std::span<const double>(g1.data(), n);
    const auto G2 = std::span<const double>(g2.data(), n);
    return {defuzzify(params_.reducer, G1, G1, L, U), defuzzify(params_.reducer, G2, G2, L, U)};
}

NominalTerms FuzzyNominalModel::evaluate(const Vec2& q, const Vec2& dq) const {
    const std::size_t n = local_.size();
    std::array<double, kMaxFuzzyRules> lo, up, w;
    fireInto(q, lo, up);
    const auto L = std::span<const double>(lo.data(), n);
    const auto U = std::span<const double>(up.data(), n);
    double m11 = 0.0, m12 = 0.0, m22 = 0.0, g1 = 0.0, g2 = 0.0;
    if (linearWeights(params_.reducer, L, U, w)) {
        // Σ w_i y_i for every entry: the rule base is reduced once, not five times. M11 and
        // M22 are the same in every rule; a gravity line's weighted sum is the line of the
        // weighted offsets and slopes.
        double sum = 0.0, off1 = 0.0, slope1 = 0.0, off2 = 0.0, slope2 = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            sum += w[i];
            m12 += w[i] * lines_.m12[i];
            off1 += w[i] * lines_.g1Offset[i];
            slope1 += w[i] * lines_.g1Slope[i];
            off2 += w[i] * lines_.g2Offset[i];
            slope2 += w[i] * lines_.g2Slope[i];
        }
        m11 = sum * local_[0].m11;
        m22 = sum * local_[0].m22;
        g1 = off1 + slope1 * q(0);
        g2 = off2 + slope2 * q(1);
    } else {
        // The exact reducers sort by consequent: one reduction per entry. M11 and M22 are
        // the same in every rule, so their convex combination is that value.
        std::array<double, kMaxFuzzyRules> y1, y2;
        bool fired = false;
        for (std::size_t i = 0; i < n; ++i) {
            y1[i] = lines_.g1Offset[i] + lines_.g1Slope[i] * q(0);
            y2[i] = lines_.g2Offset[i] + lines_.g2Slope[i] * q(1);
            fired = fired || up[i] > 0.0;
        }
        const auto reduce = [&](const std::array<double, kMaxFuzzyRules>& y) {
            const auto Y = std::span<const double>(y.data(), n);
            return defuzzify(params_.reducer, Y, Y, L, U);
        };
        m11 = fired ? local_[0].m11 : 0.0;
        m22 = fired ? local_[0].m22 : 0.0;
        m12 = reduce(lines_.m12);  // the rules' M12, already laid out as an array
        g1 = reduce(y1);
        g2 = reduce(y2);
    }
    NominalTerms t;
    t.inertia << m11, m12, m12, m22;
    t.coriolis = coriolisTimesVelocity(q, dq);
    t.gravity = Vec2(g1, g2);
    return t;
}

Vec2 FuzzyNominalModel::coriolisTimesVelocity(const Vec2& q, const Vec2& dq) const {
    if (!params_.exactCoriolis) return Vec2::Zero();  // first order at rest: none
    return exact_.coriolis(q, dq) * dq;
}

ModelError approximationError(const NominalModel& model, const ArmParams& nominal, double domain,
                              int gridPerAxis) {
    const ArmModel exact(nominal);
    const int n = std::max(gridPerAxis, 2);
    ModelError e;
    double sumI = 0.0, sumG = 0.0, refI = 0.0, refG = 0.0;
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            const Vec2 q(-domain + 2.0 * domain * i / (n - 1),
                         -domain + 2.0 * domain * j / (n - 1));
            const Mat2 dM = model.inertia(q) - exact.inertia(q);
            const Vec2 dG = model.gravity(q) - exact.gravity(q);
            e.maxInertia = std::max(e.maxInertia, dM.cwiseAbs().maxCoeff());
            e.maxGravity = std::max(e.maxGravity, dG.cwiseAbs().maxCoeff());
            sumI += dM.squaredNorm();
            sumG += dG.squaredNorm();
            refI = std::max(refI, exact.inertia(q).cwiseAbs().maxCoeff());
            refG = std::max(refG, exact.gravity(q).cwiseAbs().maxCoeff());
        }
    }
    const double count = static_cast<double>(n) * n;
    e.rmsInertia = std::sqrt(sumI / (4.0 * count));  // over all four entries of M
    e.rmsGravity = std::sqrt(sumG / (2.0 * count));
    e.maxRelInertia = refI > 0.0 ? e.maxInertia / refI : 0.0;
    e.maxRelGravity = refG > 0.0 ? e.maxGravity / refG : 0.0;
    e.rmsRelInertia = refI > 0.0 ? e.rmsInertia / refI : 0.0;
    e.rmsRelGravity = refG > 0.0 ? e.rmsGravity / refG : 0.0;
    return e;
}

}  // namespace sa
