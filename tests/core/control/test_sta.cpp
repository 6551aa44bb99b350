// The super-twisting law: its Lyapunov certificate against a brute-force evaluation of
// the definition, its refusal of uncertified gains, and finite-time convergence on a
// double integrator within the bound the certificate predicts.
#include <QTest>

#include <cmath>
#include <memory>

#include "Tolerance.h"
#include "control/ControlParams.h"
#include "control/Sta.h"
#include "control/SuperTwisting.h"

namespace {

/// M̂ = I, Ĉ = Ĝ = 0: each joint of the "arm" is the double integrator ẍ = Γ + d.
class DoubleIntegrator final : public sa::NominalModel {
  public:
    [[nodiscard]] sa::Mat2 inertia(const sa::Vec2&) const override { return sa::Mat2::Identity(); }
    [[nodiscard]] sa::Vec2 coriolisTimesVelocity(const sa::Vec2&, const sa::Vec2&) const override {
        return sa::Vec2::Zero();
    }
    [[nodiscard]] sa::Vec2 gravity(const sa::Vec2&) const override { return sa::Vec2::Zero(); }
    [[nodiscard]] std::string_view name() const override { return "double integrator"; }
};

/// The certificate straight from its definition, by sampling the unit circle: for V = ζᵀPζ
/// and ζ̇ = (Aζ + e₂ρ)/|ζ₁|, |ρ| ≤ L|ζ₁|, the worst |ζ₁|V̇ in direction ζ is
/// ζᵀ(AᵀP + PA)ζ + 2L|ζ₁||(Pζ)₂|. Returns γ = min(−that) / √λmax(P) and P.
struct Oracle {
    double gamma;
    double p[2][2];
};
Oracle oracle(double k1, double k2, double L) {
    Oracle o{};
    const double P[2][2] = {{0.5 * (4 * k2 + k1 * k1), -0.5 * k1}, {-0.5 * k1, 1.0}};
    const double A[2][2] = {{-0.5 * k1, 0.5}, {-k2, 0.0}};
    double worst = 1e300;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const double th = 2.0 * M_PI * i / n;
        const double z[2] = {std::cos(th), std::sin(th)};
        double Az[2], Pz[2];
        for (int r = 0; r < 2; ++r) {
            Az[r] = A[r][0] * z[0] + A[r][1] * z[1];
            Pz[r] = P[r][0] * z[0] + P[r][1] * z[1];
        }
        // d/dt ζᵀPζ = 2 (Pζ)ᵀ ζ̇
        const double vdot =
            2.0 * (Pz[0] * Az[0] + Pz[1] * Az[1]) + 2.0 * L * std::abs(z[0]) * std::abs(Pz[1]);
        worst = std::min(worst, -vdot);
    }
    const double tr = P[0][0] + P[1][1], det = P[0][0] * P[1][1] - P[0][1] * P[1][0];
    const double lmax = 0.5 * tr + std::sqrt(0.25 * tr * tr - det);
    o.gamma = worst / std::sqrt(lmax);
    for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) o.p[r][c] = P[r][c];
    return o;
}

}  // namespace

class TestSta : public QObject {
    Q_OBJECT
  private slots:
    void certificateMatchesTheDefinition() {
        for (const auto& [c1, c2, L] : {std::array{3.0, 3.0, 10.0}, std::array{2.0, 2.0, 1.0},
                                        std::array{4.0, 4.0, 0.3}, std::array{1.5, 1.1, 1.0}}) {
            const sa::StaCertificate c = sa::staCertificate(c1 * std::sqrt(L), c2 * L, L);
            const Oracle o = oracle(c1 * std::sqrt(L), c2 * L, L);
            SA_COMPARE_NEAR(c.gamma, o.gamma, 1e-6 * std::abs(o.gamma) + 1e-9);
            SA_COMPARE_NEAR(c.p11, o.p[0][0], 1e-15);
            SA_COMPARE_NEAR(c.p12, o.p[0][1], 1e-15);
        }
    }
    void levantsClassicGainsAreNotCertifiedAndRefused() {
        // k₁ = 1.5√L, k₂ = 1.1L: this quadratic V does not prove it (its derivative is
        // positive in some direction), so the parameter check refuses it by name.
        QVERIFY(sa::staCertificate(1.5, 1.1, 1.0).gamma < 0.0);
        sa::StaParams p;
        p.c1 = 1.5;
        p.c2 = 1.1;
        SA_EXPECT_FIELD_ERROR(p.check("sta"), "sta.c2");
        sa::StaParams ok;
        ok.check("sta");  // the defaults pass
        QVERIFY(sa::staCertificate(ok.k1(), ok.k2(), ok.L).gamma > 0.0);
    }
    void doubleIntegratorReachesWithinTheBound() {
        // ẍ = Γ + d(t) per joint, d with |ḋ| ≤ L; s = ẋ + λx, ṡ = u + d. Fine control
        // rate, RK4 between samples. s and ṡ must reach a band of the discretisation's
        // size and stay there, no later than T ≤ 2 V^½(0)/γ.
        sa::ControlParams p;
        p.sta.L = 4.0;
        const double L = p.sta.L, k1 = p.sta.k1(), k2 = p.sta.k2(), lambda = p.linear.lambda;
        sa::Sta c(p, std::make_shared<DoubleIntegrator>());
        const double w[2] = {2.0, 0.5};  // d_i = (0.9 L / ω_i) sin(ω_i t + 0.3): |ḋ| ≤ 0.9L
        auto d = [&](int i, double t) { return 0.9 * L / w[i] * std::sin(w[i] * t + 0.3); };
        sa::ArmState x{{0.4, -0.2}, {0.0, 0.3}};
        const sa::ReferenceSample ref{};  // regulate to 0
        const double dt = 1e-4, T = 12.0;
        const long n = std::lround(T / dt);
        double reached[2] = {-1.0, -1.0};  // last time outside the band
        const sa::Vec2 s0 = sa::Sta::slidingSurface(p, x, ref);
        for (long k = 0; k < n; ++k) {
            const double t = k * dt;
            const sa::Vec2 tau = c.compute(x, ref, t).torque;
            c.advance(x, ref, tau, dt);
            for (int i = 0; i < 2; ++i) {
                const double s = x.dq(i) + lambda * x.q(i);
                const double sdot = tau(i) + d(i, t) + lambda * x.dq(i);
                if (std::abs(s) > 1e-5 || std::abs(sdot) > 0.05) reached[i] = t;
            }
            // RK4 on (q, q̇) under the held Γ and the time-varying d.
            const int sub = 4;
            const double h = dt / sub;
            for (int j = 0; j < sub; ++j) {
                const double ts = t + j * h;
                auto acc = [&](double tt) {
                    return sa::Vec2(tau(0) + d(0, tt), tau(1) + d(1, tt));
                };
                const sa::Vec2 a1 = acc(ts), a2 = acc(ts + 0.5 * h), a4 = acc(ts + h);
                const sa::Vec2 v1 = x.dq, v2 = x.dq + 0.5 * h * a1, v3 = x.dq + 0.5 * h * a2,
                               v4 = x.dq + h * a2;
                x.q += h / 6.0 * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
                x.dq += h / 6.0 * (a1 + 4.0 * a2 + a4);
            }
        }
        const Oracle o = oracle(k1, k2, L);
        QVERIFY(o.gamma > 0.0);
        for (int i = 0; i < 2; ++i) {
            // ζ(0) = (|s₀|^½ sign s₀, v(0) + d(0)), v(0) = 0.
            const double z1 = std::copysign(std::sqrt(std::abs(s0(i))), s0(i)), z2 = d(i, 0.0);
            const double V0 = o.p[0][0] * z1 * z1 + 2.0 * o.p[0][1] * z1 * z2 + o.p[1][1] * z2 * z2;
            const double bound = 2.0 * std::sqrt(V0) / o.gamma;
            std::printf("joint %d: reached at %.4f s, bound %.4f s\n", i + 1, reached[i] + dt,
                        bound);
            QVERIFY(reached[i] > 0.05);         // it did start outside the band
            QVERIFY(reached[i] < T - 1.0);      // and settled well before the end
            QVERIFY(reached[i] + dt <= bound);  // within the certified time
            SA_COMPARE_NEAR(bound, sa::staCertificate(k1, k2, L).timeBound(s0(i), z2),
                            1e-6 * bound);
        }
        // The integral converged to −d: v = −D on the second-order sliding set.
        for (int i = 0; i < 2; ++i) SA_COMPARE_NEAR(c.integral()(i), -d(i, T), 0.02);
        c.reset();
        QCOMPARE(c.stateNorm().norm(), 0.0);
    }
};

QTEST_APPLESS_MAIN(TestSta)
#include "test_sta.moc"
