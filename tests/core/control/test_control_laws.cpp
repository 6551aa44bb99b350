// Each law's derivation checked against the exact model: with M̂ = M, Ĉ = C, Ĝ = G the
// sliding variable must obey exactly the reaching dynamics the law was designed for.
#include <QTest>

#include <cmath>
#include <cstring>
#include <memory>

#include "ClosedLoop.h"
#include "Tolerance.h"
#include "control/ComputedTorque.h"
#include "control/Fsmc.h"
#include "control/LinearSurfaceSmc.h"
#include "control/Nftsmc.h"
#include "control/Ntsmc.h"
#include "control/Smc.h"
#include "control/SwitchingFunction.h"
#include "control/Tsmc.h"

namespace {

const sa::ArmModel kArm{};
std::shared_ptr<const sa::NominalModel> exactModel() {
    return std::make_shared<sa::ExactNominalModel>(sa::ArmParams{});
}

/// A generic state away from the reference (e ≠ 0, ė ≠ 0 on both joints).
const sa::ArmState kState{{0.3, -0.4}, {0.7, -1.1}};
const double kTime = 0.9;

/// Ṡ of eq. (10), written out here independently of Nftsmc.
double eq10(const sa::NftsmcParams& p, double e, double de, double dde) {
    return de + p.alpha * p.k1 * std::pow(std::abs(e), p.alpha - 1) * de +
           p.beta * p.k2 * std::pow(std::abs(de), p.beta - 1) * dde;
}

double eq9(const sa::NftsmcParams& p, double e, double de) {
    auto sp = [](double v, double a) { return std::copysign(std::pow(std::abs(v), a), v); };
    return e + p.k1 * sp(e, p.alpha) + p.k2 * sp(de, p.beta);
}

/// One RK4 step of the exact arm under a held torque (h may be negative).
sa::ArmState rk4(const sa::ArmState& x, const sa::Vec2& tau, double h) {
    auto f = [&](const sa::ArmState& s) { return kArm.acceleration(s, tau); };
    const sa::Vec2 a1 = f(x);
    const sa::ArmState x2{x.q + 0.5 * h * x.dq, x.dq + 0.5 * h * a1};
    const sa::Vec2 a2 = f(x2);
    const sa::ArmState x3{x.q + 0.5 * h * x2.dq, x.dq + 0.5 * h * a2};
    const sa::Vec2 a3 = f(x3);
    const sa::ArmState x4{x.q + h * x3.dq, x.dq + h * a3};
    const sa::Vec2 a4 = f(x4);
    return {x.q + h / 6 * (x.dq + 2 * x2.dq + 2 * x3.dq + x4.dq),
            x.dq + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)};
}

/// The bracket of eq. (18) written out: k01 S + (k02 + a0 + a1‖q‖ + a2‖q̇‖²) w.
sa::Vec2 reaching(const sa::ReachingParams& r, const sa::Vec2& S, const sa::Vec2& w,
                  const sa::ArmState& x) {
    const double K = r.k02 + r.a0 + r.a1 * x.q.norm() + r.a2 * x.dq.squaredNorm();
    return r.k01 * S + K * w;
}

/// The fsmc law as it shipped before fsmc became the adaptive model-free law: the
/// linear-surface law on the nominal model with the three-rule fuzzy switching function
/// hard-wired. Kept here as the reference that smc with switching "fuzzy" must reproduce.
class LegacyFsmc final : public sa::LinearSurfaceSmc {
  public:
    LegacyFsmc(const sa::ControlParams& p, std::shared_ptr<const sa::NominalModel> m)
        : LinearSurfaceSmc(sa::ControllerKind::Smc, p, std::move(m)) {}

  private:
    [[nodiscard]] double switchingTerm(double s, double layer) const override {
        return sa::fuzzySwitching(s / layer);
    }
};

bool sameBits(const sa::Vec2& a, const sa::Vec2& b) {
    return std::memcmp(a.data(), b.data(), sizeof(double) * 2) == 0;
}

}  // namespace

class TestControlLaws : public QObject {
    Q_OBJECT
  private slots:
    void nftsmcEquivalentControlHoldsSdotZero() {
        sa::ControlParams p;
        const sa::Nftsmc c(sa::ControllerKind::Nftsmc, p, exactModel());
        const sa::ReferenceSample r = sa::test::paperSine(kTime);
        const sa::ControlOutput out = c.compute(kState, r, kTime);
        const sa::Vec2 dde = kArm.acceleration(kState, out.equivalent) - r.ddq;
        const sa::Vec2 e = kState.q - r.q, de = kState.dq - r.dq;
        for (int i = 0; i < 2; ++i) {
            SA_COMPARE_NEAR(out.sliding(i), eq9(p.nftsmc, e(i), de(i)), 1e-15);
            SA_COMPARE_NEAR(eq10(p.nftsmc, e(i), de(i), dde(i)), 0.0, 1e-12);
        }
        SA_COMPARE_NEAR((out.torque - out.equivalent - out.switching).norm(), 0.0, 1e-15);
    }
    void nftsmcSdotZeroAlongTheTrajectory() {
        // Independent of eq. (10): hold Γe and difference S(t) along the true motion.
        sa::ControlParams p;
        const sa::Nftsmc c(sa::ControllerKind::Nftsmc, p, exactModel());
        const sa::Vec2 tau = c.compute(kState, sa::test::paperSine(kTime), kTime).equivalent;
        const double h = 1e-4;
        const sa::ArmState xp = rk4(kState, tau, h), xm = rk4(kState, tau, -h);
        const sa::ReferenceSample rp = sa::test::paperSine(kTime + h);
        const sa::ReferenceSample rm = sa::test::paperSine(kTime - h);
        for (int i = 0; i < 2; ++i) {
            const double sp = eq9(p.nftsmc, xp.q(i) - rp.q(i), xp.dq(i) - rp.dq(i));
            const double sm = eq9(p.nftsmc, xm.q(i) - rm.q(i), xm.dq(i) - rm.dq(i));
            SA_COMPARE_NEAR((sp - sm) / (2 * h), 0.0, 1e-6);
        }
    }
    void nftsmcOnTheSurface() {
        // A state with S = 0 on both joints: ė solved from eq. (9) for given e.
        sa::ControlParams p;
        const sa::NftsmcParams& s = p.nftsmc;
        const sa::ReferenceSample r = sa::test::paperSine(kTime);
        sa::ArmState x;
        for (int i = 0; i < 2; ++i) {
            const double e = i == 0 ? 0.15 : -0.07;
            const double de = -std::copysign(
                std::pow((std::abs(e) + s.k1 * std::pow(std::abs(e), s.alpha)) / s.k2,
                         1.0 / s.beta),
                e);
            x.q(i) = r.q(i) + e;
            x.dq(i) = r.dq(i) + de;
        }
        const sa::Nftsmc c(sa::ControllerKind::Nftsmc, p, exactModel());
        const sa::ControlOutput out = c.compute(x, r, kTime);
        SA_COMPARE_NEAR(out.sliding.norm(), 0.0, 1e-14);
        SA_COMPARE_NEAR(out.switching.norm(), 0.0, 1e-13);
        const sa::Vec2 dde = kArm.acceleration(x, out.torque) - r.ddq;
        for (int i = 0; i < 2; ++i)
            SA_COMPARE_NEAR(eq10(s, x.q(i) - r.q(i), x.dq(i) - r.dq(i), dde(i)), 0.0, 1e-12);
    }
    void nftsmcReachingLawIsEq15() {
        // With D = 0, eq. (15): Ṡ = βk₂|ė|^(β−1) (−k01 S − K sw(S)).
        sa::ControlParams p;
        p.controller.switching = sa::SwitchingKind::Tanh;
        const sa::Nftsmc c(sa::ControllerKind::NftsmcT2, p, exactModel());
        QVERIFY(c.kind() == sa::ControllerKind::NftsmcT2);
        const sa::ReferenceSample r = sa::test::paperSine(kTime);
        const sa::ControlOutput out = c.compute(kState, r, kTime);
        const sa::Vec2 dde = kArm.acceleration(kState, out.torque) - r.ddq;
        const sa::Vec2 e = kState.q - r.q, de = kState.dq - r.dq;
        const double layer = p.controller.boundaryLayer +
                             p.nftsmc.k1 * std::pow(p.controller.boundaryLayer, p.nftsmc.alpha);
        SA_COMPARE_NEAR(sa::Nftsmc::layerWidth(p), layer, 1e-15);
        const sa::Vec2 w(std::tanh(out.sliding(0) / layer), std::tanh(out.sliding(1) / layer));
        const sa::Vec2 bracket = reaching(p.reaching, out.sliding, w, kState);
        for (int i = 0; i < 2; ++i) {
            const double gain =
                p.nftsmc.beta * p.nftsmc.k2 * std::pow(std::abs(de(i)), p.nftsmc.beta - 1);
            SA_COMPARE_NEAR(eq10(p.nftsmc, e(i), de(i), dde(i)), -gain * bracket(i), 1e-11);
        }
    }
    void computedTorqueGivesPdErrorDynamics() {
        sa::ControlParams p;
        const sa::ComputedTorque c(p, exactModel());
        const sa::ReferenceSample r = sa::test::paperSine(kTime);
        const sa::ControlOutput out = c.compute(kState, r, kTime);
        const sa::Vec2 e = kState.q - r.q, de = kState.dq - r.dq;
        const sa::Vec2 dde = kArm.acceleration(kState, out.torque) - r.ddq;
        const sa::Vec2 expected = -p.ctc.kd * de - p.ctc.kp * e;
        for (int i = 0; i < 2; ++i) SA_COMPARE_NEAR(dde(i), expected(i), 1e-12);
        QCOMPARE(out.switching.norm(), 0.0);
        SA_COMPARE_NEAR((out.sliding - (de + p.ctc.kp / p.ctc.kd * e)).norm(), 0.0, 1e-15);
    }
    void linearLawsReachAsDesigned() {
        // smc with sat and with fuzzy switching: ṡ = ë + λė = −k01 s − K w(s) on the exact model.
        sa::ControlParams p;
        p.controller.boundaryLayer = 2.0;  // keep s inside the layer, where w is not ±1
        const sa::ReferenceSample r = sa::test::paperSine(kTime);
        const sa::Vec2 e = kState.q - r.q, de = kState.dq - r.dq;
        const sa::Vec2 s = de + p.linear.lambda * e;
        const double phi = p.linear.lambda * p.controller.boundaryLayer;  // λφ
        SA_COMPARE_NEAR(sa::Smc::layerWidth(p), phi, 1e-15);
        QVERIFY(s.cwiseAbs().maxCoeff() < phi);
        const sa::Smc smc(p, exactModel());
        sa::ControlParams pf = p;
        pf.controller.switching = sa::SwitchingKind::Fuzzy;
        const sa::Smc fsmc(pf, exactModel());
        const sa::Vec2 wSat(std::clamp(s(0) / phi, -1.0, 1.0), std::clamp(s(1) / phi, -1.0, 1.0));
        const sa::Vec2 wFuzzy(sa::fuzzySwitching(s(0) / phi), sa::fuzzySwitching(s(1) / phi));
        for (const auto& [law, w] : {std::pair<const sa::Controller*, sa::Vec2>{&smc, wSat},
                                     std::pair<const sa::Controller*, sa::Vec2>{&fsmc, wFuzzy}}) {
            const sa::ControlOutput out = law->compute(kState, r, kTime);
            const sa::Vec2 dde = kArm.acceleration(kState, out.torque) - r.ddq;
            const sa::Vec2 sdot = dde + p.linear.lambda * de;
            const sa::Vec2 expected = -reaching(p.reaching, s, w, kState);
            for (int i = 0; i < 2; ++i) {
                SA_COMPARE_NEAR(out.sliding(i), s(i), 1e-15);
                SA_COMPARE_NEAR(sdot(i), expected(i), 1e-11);
            }
        }
        QVERIFY(std::abs(wSat(0) - wFuzzy(0)) > 1e-3);  // the two laws really differ
    }
    void smcWithFuzzySwitchingIsTheLegacyFsmc() {
        // The paper's comparison (masses × 1.1, Γext, 20 s at 1 kHz), closed through RK4:
        // at every step smc with switching "fuzzy" gives the legacy fsmc torque to the bit.
        sa::ControlParams p;
        p.controller.kind = sa::ControllerKind::Smc;
        p.controller.switching = sa::SwitchingKind::Fuzzy;
        const LegacyFsmc legacy(p, exactModel());
        const auto smc = sa::makeController(p, exactModel());
        sa::ArmParams plant;
        plant.m1 *= 1.1;
        plant.m2 *= 1.1;
        const sa::ArmModel truth(plant);
        sa::ArmState x{{0.2, 0.8}, {0.0, 0.0}};
        const double dt = 1e-3;
        long differing = 0;
        for (long i = 0; i < 20000; ++i) {
            const double t = i * dt;
            const sa::ReferenceSample r = sa::test::paperSine(t);
            const sa::ControlOutput a = legacy.compute(x, r, t);
            const sa::ControlOutput b = smc->compute(x, r, t);
            if (!sameBits(a.torque, b.torque) || !sameBits(a.sliding, b.sliding)) ++differing;
            const sa::Vec2 tau = a.torque + sa::test::paperDisturbance(t);
            // One RK4 step of the true arm under the held torque.
            auto f = [&](const sa::ArmState& s) { return truth.acceleration(s, tau); };
            const sa::Vec2 a1 = f(x);
            const sa::ArmState x2{x.q + 0.5 * dt * x.dq, x.dq + 0.5 * dt * a1};
            const sa::Vec2 a2 = f(x2);
            const sa::ArmState x3{x.q + 0.5 * dt * x2.dq, x.dq + 0.5 * dt * a2};
            const sa::Vec2 a3 = f(x3);
            const sa::ArmState x4{x.q + dt * x3.dq, x.dq + dt * a3};
            const sa::Vec2 a4 = f(x4);
            x = {x.q + dt / 6 * (x.dq + 2 * x2.dq + 2 * x3.dq + x4.dq),
                 x.dq + dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4)};
        }
        QCOMPARE(differing, 0L);
        QVERIFY((x.q - sa::test::paperSine(20.0).q).norm() < 0.01);  // it did track
        // And the choice matters: inside a wide layer sat gives another torque.
        p.controller.boundaryLayer = 2.0;
        const auto fuzzyWide = sa::makeController(p, exactModel());
        p.controller.switching = sa::SwitchingKind::Saturation;
        const auto satWide = sa::makeController(p, exactModel());
        const sa::ReferenceSample r = sa::test::paperSine(kTime);
        QVERIFY(!sameBits(satWide->compute(kState, r, kTime).torque,
                          fuzzyWide->compute(kState, r, kTime).torque));
    }
    void tsmcReachesAsDesigned() {
        // ṡ = ë + bγ|e|^(γ−1) ė = −k01 s − K sw(s) wherever the cap is inactive.
        sa::ControlParams p;
        const sa::Tsmc c(p, exactModel());
        const sa::ReferenceSample r = sa::test::paperSine(kTime);
        const sa::ControlOutput out = c.compute(kState, r, kTime);
        const sa::Vec2 e = kState.q - r.q, de = kState.dq - r.dq;
        const sa::Vec2 dde = kArm.acceleration(kState, out.torque) - r.ddq;
        const auto& t = p.tsmc;
        for (int i = 0; i < 2; ++i) {
            QVERIFY(std::pow(std::abs(e(i)), t.gamma - 1) < t.maxSingular);
            const double s = de(i) + t.b * std::copysign(std::pow(std::abs(e(i)), t.gamma), e(i));
            SA_COMPARE_NEAR(out.sliding(i), s, 1e-15);
            const double sdot =
                dde(i) + t.b * t.gamma * std::pow(std::abs(e(i)), t.gamma - 1) * de(i);
            const double layer = t.b * std::pow(p.controller.boundaryLayer, t.gamma);  // bφ^γ
            const double w = sa::switching(p.controller.switching, s, layer);
            const double K = p.reaching.k02 + p.reaching.a0 + p.reaching.a1 * kState.q.norm() +
                             p.reaching.a2 * kState.dq.squaredNorm();
            SA_COMPARE_NEAR(sdot, -p.reaching.k01 * s - K * w, 1e-11);
        }
    }
    void tsmcSingularityIsCapped() {
        sa::TsmcParams t;
        // e = 0 with ė ≠ 0: |e|^(γ−1) = ∞, the cap gives −bγ·maxSingular·ė.
        SA_COMPARE_NEAR(sa::Tsmc::equivalentErrorAcceleration(t, 0.0, 0.5),
                        -t.b * t.gamma * t.maxSingular * 0.5, 1e-12);
        SA_COMPARE_NEAR(sa::Tsmc::equivalentErrorAcceleration(t, -1e-12, 0.5),
                        -t.b * t.gamma * t.maxSingular * 0.5, 1e-12);
        // Far from e = 0 the cap is inactive.
        SA_COMPARE_NEAR(sa::Tsmc::equivalentErrorAcceleration(t, 0.1, 0.5),
                        -t.b * t.gamma * std::pow(0.1, t.gamma - 1) * 0.5, 1e-12);
        // And the singular term grows without the cap as e → 0: the weakness is real.
        QVERIFY(std::pow(1e-6, t.gamma - 1) > t.maxSingular);
    }
    void ntsmcReachesAsDesigned() {
        // ṡ = ė + (p/q)/b |ė|^(p/q−1) ë = (p/q)/b |ė|^(p/q−1) (−k01 s − K sw(s)).
        sa::ControlParams p;
        const sa::Ntsmc c(p, exactModel());
        const sa::ReferenceSample r = sa::test::paperSine(kTime);
        const sa::ControlOutput out = c.compute(kState, r, kTime);
        const sa::Vec2 e = kState.q - r.q, de = kState.dq - r.dq;
        const sa::Vec2 dde = kArm.acceleration(kState, out.torque) - r.ddq;
        const auto& n = p.ntsmc;
        for (int i = 0; i < 2; ++i) {
            const double s = e(i) + std::copysign(std::pow(std::abs(de(i)), n.pq), de(i)) / n.b;
            SA_COMPARE_NEAR(out.sliding(i), s, 1e-15);
            const double g = n.pq / n.b * std::pow(std::abs(de(i)), n.pq - 1);
            const double w =
                sa::switching(p.controller.switching, s, p.controller.boundaryLayer);  // φ
            const double K = p.reaching.k02 + p.reaching.a0 + p.reaching.a1 * kState.q.norm() +
                             p.reaching.a2 * kState.dq.squaredNorm();
            SA_COMPARE_NEAR(de(i) + g * dde(i), g * (-p.reaching.k01 * s - K * w), 1e-11);
        }
    }
    void factoryBuildsEveryKind() {
        for (sa::ControllerKind k : sa::allControllers()) {
            sa::ControlParams p;
            p.controller.kind = k;
            const auto c = sa::makeController(p, exactModel());
            QVERIFY(c != nullptr);
            QVERIFY(c->kind() == k);
            const sa::ControlOutput out = c->compute(kState, sa::test::paperSine(kTime), kTime);
            QVERIFY(out.torque.allFinite());
        }
        sa::ControlParams p;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sa::makeController(p, nullptr));
    }
    void setParamsTakesEffect() {
        sa::ControlParams p;
        p.controller.kind = sa::ControllerKind::Smc;
        auto c = sa::makeController(p, exactModel());
        const sa::ReferenceSample r = sa::test::paperSine(kTime);
        const sa::Vec2 before = c->compute(kState, r, kTime).sliding;
        p.linear.lambda *= 2.0;
        c->setParams(p);
        const sa::Vec2 after = c->compute(kState, r, kTime).sliding;
        const sa::Vec2 e = kState.q - r.q;
        SA_COMPARE_NEAR((after - before - 0.5 * p.linear.lambda * e).norm(), 0.0, 1e-14);
    }
};

QTEST_APPLESS_MAIN(TestControlLaws)
#include "test_control_laws.moc"
