#include "control/Fsmc.h"

#include <algorithm>
#include <cmath>

#include "control/LinearSurfaceSmc.h"
#include "control/SwitchingFunction.h"

namespace sa {

namespace {

constexpr double kCentre0 = -2.0;  // rad, the first set's centre; spacing 1 rad
constexpr double kSigma = 0.5;     // rad

double dot(const Fsmc::Basis& a, const Fsmc::Basis& b) {
    double v = 0.0;
    for (int j = 0; j < Fsmc::kRules; ++j) v += a[j] * b[j];
    return v;
}

}  // namespace

Fsmc::Fsmc(const ControlParams& p, std::shared_ptr<const NominalModel>) : params_(p) {
    reset();
}

Fsmc::Basis Fsmc::basis(const Vec2& q) {
    std::array<std::array<double, kSetsPerAngle>, 2> mu{};
    for (int a = 0; a < 2; ++a) {
        for (int k = 0; k < kSetsPerAngle; ++k) {
            const double z = (q(a) - (kCentre0 + k)) / kSigma;
            mu[a][k] = std::exp(-0.5 * z * z);
        }
    }
    Basis xi{};
    double sum = 0.0;
    for (int i = 0; i < kSetsPerAngle; ++i) {
        for (int j = 0; j < kSetsPerAngle; ++j) {
            xi[i * kSetsPerAngle + j] = mu[0][i] * mu[1][j];
            sum += xi[i * kSetsPerAngle + j];
        }
    }
    // Far outside every set all memberships underflow: fall back to the nearest corner
    // rule rather than divide by zero.
    if (!(sum > 0.0)) {
        const auto nearest = [](double v) {
            return std::clamp(static_cast<int>(std::lround(v - kCentre0)), 0, kSetsPerAngle - 1);
        };
        xi.fill(0.0);
        xi[nearest(q(0)) * kSetsPerAngle + nearest(q(1))] = 1.0;
        return xi;
    }
    for (double& v : xi) v /= sum;
    return xi;
}

const Fsmc::Basis& Fsmc::basisAt(const Vec2& q) const {
    // An equal q gives the same ξ (±0 give the same; a NaN never matches and is recomputed).
    if (!(q(0) == memoQ_(0) && q(1) == memoQ_(1))) {
        memoXi_ = basis(q);
        memoQ_ = q;
    }
    return memoXi_;
}

ControlOutput Fsmc::compute(const ArmState& x, const ReferenceSample& r, double) const {
    const ControlParams& p = params_;
    const double lambda = p.linear.lambda;
    const double layer = LinearSurfaceSmc::layerWidth(p);  // λφ, the same layer as smc's
    const Basis& xi = basisAt(x.q);
    ControlOutput out;
    for (int i = 0; i < 2; ++i) {
        const double de = x.dq(i) - r.dq(i);
        const double s = de + lambda * (x.q(i) - r.q(i));
        const Joint& jp = joints_[static_cast<std::size_t>(i)];
        const double f = dot(jp.thetaF, xi);
        const double g = std::max(dot(jp.thetaG, xi), p.fsmc.gMin);  // ≥ gMin by projection
        const double w = fuzzySwitching(s / layer);
        out.sliding(i) = s;
        out.equivalent(i) = (r.ddq(i) - lambda * de - f) / g;
        out.switching(i) = -(p.reaching.k01 * s + jp.k * w) / g;
    }
    out.torque = out.equivalent + out.switching;
    return out;
}

void Fsmc::advance(const ArmState& x, const ReferenceSample& r, const Vec2& applied, double dt) {
    const ControlParams& p = params_;
    const FsmcParams& a = p.fsmc;
    const double layer = LinearSurfaceSmc::layerWidth(p);
    const Basis& xi = basisAt(x.q);
    for (int i = 0; i < 2; ++i) {
        const double s = (x.dq(i) - r.dq(i)) + p.linear.lambda * (x.q(i) - r.q(i));
        const double u = applied(i);
        Joint& jp = joints_[static_cast<std::size_t>(i)];
        // Explicit Euler on the Lyapunov laws, then the projection onto each box (for a
        // box the projection is the clamp, and a step that leaves the box is cut back).
        for (int j = 0; j < kRules; ++j) {
            jp.thetaF[j] = std::clamp(jp.thetaF[j] + dt * a.gammaF * s * xi[j], -a.fMax, a.fMax);
            jp.thetaG[j] = std::clamp(jp.thetaG[j] + dt * a.gammaG * s * xi[j] * u, a.gMin, a.gMax);
        }
        jp.k = std::clamp(jp.k + dt * a.gammaK * s * fuzzySwitching(s / layer), 0.0, a.kMax);
    }
}

void Fsmc::reset() {
    for (Joint& jp : joints_) {
        jp.thetaF.fill(0.0);
        jp.thetaG.fill(std::clamp(params_.fsmc.g0, params_.fsmc.gMin, params_.fsmc.gMax));
        jp.k = 0.0;
    }
}

Vec2 Fsmc::stateNorm() const {
    Vec2 n;
    for (int i = 0; i < 2; ++i) {
        const Joint& jp = joints_[static_cast<std::size_t>(i)];
        n(i) = std::sqrt(dot(jp.thetaF, jp.thetaF) + dot(jp.thetaG, jp.thetaG) + jp.k * jp.k);
    }
    return n;
}

std::vector<double> Fsmc::saveState() const {
    std::vector<double> out;
    out.reserve(2 * (2 * kRules + 1));
    for (const Joint& jp : joints_) {
        out.insert(out.end(), jp.thetaF.begin(), jp.thetaF.end());
        out.insert(out.end(), jp.thetaG.begin(), jp.thetaG.end());
        out.push_back(jp.k);
    }
    return out;
}

void Fsmc::loadState(std::span<const double> state) {
    expectStateSize(state, 2 * (2 * kRules + 1));
    const double* in = state.data();
    for (Joint& jp : joints_) {
        std::copy_n(in, kRules, jp.thetaF.begin());
        in += kRules;
        std::copy_n(in, kRules, jp.thetaG.begin());
        in += kRules;
        jp.k = *in++;
    }
}

}  // namespace sa
