// Joint friction against the energy it must take: a free swing of the analytic plant loses
// exactly ∫ Σ φⱼ ωⱼ dt (to the integrator's accuracy), the Bullet plant loses the same within
// its first-order error; the law is −b ω − c sat(ω/v₀) (hand values, and below v₀ the plant of
// a damper b + c/v₀), friction is of the joints' own rates, and none is none.
#include <QTest>

#include <algorithm>
#include <cmath>
#include <vector>

#include "Tolerance.h"
#include "dynamics/AnalyticPlant.h"
#include "dynamics/ArmModel.h"
#include "dynamics/BulletPlant.h"
#include "dynamics/Friction.h"

namespace {

constexpr double kH = 1e-4;
constexpr int kSteps = 20000;  // 2 s

// The friction's power Σ φⱼ(ωⱼ) ωⱼ at the joints' rates ω₁ = q̇₁, ω₂ = q̇₂ − q̇₁.
double power(const sa::FrictionParams& f, const sa::Vec2& dq) {
    const double w1 = dq(0), w2 = dq(1) - dq(0);
    const sa::JointFriction law(f);
    return law.torque(w1) * w1 + law.torque(w2) * w2;
}

struct Swing {
    double energyChange = 0.0;  // E(T) − E(0)
    double work = 0.0;          // ∫ friction power dt, Simpson's rule over the steps
};

Swing swing(sa::Plant& plant, const sa::FrictionParams& f) {
    const sa::ArmModel model{sa::ArmParams{}};
    const sa::ArmState x0{sa::Vec2(1.0, 1.5), sa::Vec2(0.0, 0.0)};
    plant.setFriction(f);
    plant.reset(x0);
    std::vector<double> p{power(f, x0.dq)};
    for (int k = 0; k < kSteps; ++k) {
        plant.advance(sa::Vec2::Zero(), kH);
        p.push_back(power(f, plant.state().dq));
    }
    Swing s;
    s.energyChange = model.energy(plant.state()) - model.energy(x0);
    for (int k = 0; k + 2 <= kSteps; k += 2)
        s.work += kH / 3.0 * (p[k] + 4.0 * p[k + 1] + p[k + 2]);
    return s;
}

}  // namespace

class TestFriction : public QObject {
    Q_OBJECT
  private slots:
    void analyticSwingLosesTheFrictionsWork_data() {
        QTest::addColumn<double>("viscous");
        QTest::addColumn<double>("coulomb");
        QTest::newRow("viscous") << 0.3 << 0.0;
        QTest::newRow("viscous and Coulomb") << 0.3 << 0.2;
    }
    void analyticSwingLosesTheFrictionsWork() {
        QFETCH(double, viscous);
        QFETCH(double, coulomb);
        const sa::FrictionParams f{.viscous = viscous, .coulomb = coulomb};
        sa::AnalyticPlant plant(sa::ArmParams{}, sa::CoriolisForm::Correct);
        const Swing s = swing(plant, f);
        QVERIFY(s.energyChange < -1.0);  // a real loss, of several joules
        SA_COMPARE_NEAR(s.energyChange, s.work, 1e-8 * std::abs(s.work));
    }

    void bulletAgreesWithinItsFirstOrderError() {
        const sa::FrictionParams f{.viscous = 0.3, .coulomb = 0.2};
        sa::AnalyticPlant analytic(sa::ArmParams{}, sa::CoriolisForm::Correct);
        sa::BulletPlant bullet(sa::ArmParams{});
        const Swing a = swing(analytic, f), b = swing(bullet, f);
        // Semi-implicit Euler at 0.1 ms: the loss within 1 % (docs/model.md §2: first order).
        SA_COMPARE_NEAR(b.energyChange, a.energyChange, 1e-2 * std::abs(a.energyChange));
        // And its own energy balance holds to the same order.
        SA_COMPARE_NEAR(b.energyChange, b.work, 1e-2 * std::abs(b.work));
        // The same arm and friction at half the step: the gap shrinks about twice.
        const double gap = std::abs(b.energyChange - a.energyChange);
        sa::BulletPlant finer(sa::ArmParams{}, 2);
        const double gap2 = std::abs(swing(finer, f).energyChange - a.energyChange);
        QVERIFY2(gap2 < 0.7 * gap, qPrintable(QString("%1 vs %2").arg(gap2).arg(gap)));
    }

    void theLawIsViscousPlusSaturatedCoulomb_data() {
        QTest::addColumn<double>("w");
        QTest::addColumn<double>("expected");
        // b = 0.5, c = 0.25, v₀ = 0.01: −b ω, then −c ω/v₀ within ±v₀ and −c sign ω beyond.
        QTest::newRow("at rest") << 0.0 << 0.0;
        QTest::newRow("a quarter of v0") << 0.0025 << -0.5 * 0.0025 - 0.25 * 0.25;
        QTest::newRow("minus half of v0") << -0.005 << 0.5 * 0.005 + 0.25 * 0.5;
        QTest::newRow("at v0") << 0.01 << -0.5 * 0.01 - 0.25;
        QTest::newRow("twice v0") << 0.02 << -0.5 * 0.02 - 0.25;
        QTest::newRow("fast, backwards") << -3.0 << 0.5 * 3.0 + 0.25;
    }
    void theLawIsViscousPlusSaturatedCoulomb() {
        QFETCH(double, w);
        QFETCH(double, expected);
        const sa::JointFriction law({.viscous = 0.5, .coulomb = 0.25, .smoothing = 0.01});
        SA_COMPARE_NEAR(law.torque(w), expected, 1e-15);
        SA_COMPARE_NEAR(law.torque(-w), -expected, 1e-15);  // odd in ω
    }

    void belowTheSmoothingCoulombIsADamperOfCOverV0() {
        // A small swing about the hanging pose (q = π, π) whose joint rates stay within ±v₀
        // sees b + c/v₀ of viscous friction alone: the trajectory of the plant with that
        // damper and no Coulomb term.
        const double v0 = 0.5, b = 0.1, c = 0.2;
        sa::AnalyticPlant coulomb(sa::ArmParams{}, sa::CoriolisForm::Correct);
        sa::AnalyticPlant damper(sa::ArmParams{}, sa::CoriolisForm::Correct);
        coulomb.setFriction({.viscous = b, .coulomb = c, .smoothing = v0});
        damper.setFriction({.viscous = b + c / v0, .coulomb = 0.0});
        const sa::ArmState x0{sa::Vec2(M_PI + 0.03, M_PI + 0.06), sa::Vec2(0.0, 0.0)};
        coulomb.reset(x0);
        damper.reset(x0);
        double fastest = 0.0;
        for (int k = 0; k < 2000; ++k) {
            coulomb.advance(sa::Vec2::Zero(), 1e-3);
            damper.advance(sa::Vec2::Zero(), 1e-3);
            const sa::Vec2 dq = damper.state().dq;
            fastest = std::max({fastest, std::abs(dq(0)), std::abs(dq(1) - dq(0))});
        }
        QVERIFY2(fastest > 0.05 && fastest < v0, qPrintable(QString::number(fastest)));
        SA_COMPARE_NEAR((coulomb.state().q - damper.state().q).norm(), 0.0, 1e-12);
        SA_COMPARE_NEAR((coulomb.state().dq - damper.state().dq).norm(), 0.0, 1e-12);
    }

    void frictionActsOnTheJointsOwnRates() {
        // Both links turning together at ω: the elbow does not turn (ω₂ = 0), so only the
        // shoulder's friction −b ω − c acts, on q₁ alone: Γ_f = (−b ω − c, 0).
        const sa::JointFriction law({.viscous = 0.5, .coulomb = 0.25, .smoothing = 0.01});
        const sa::Vec2 g = law.force(sa::Vec2(2.0, 2.0));
        SA_COMPARE_NEAR(g(0), -0.5 * 2.0 - 0.25, 1e-15);
        QCOMPARE(g(1), 0.0);
        // The elbow alone: φ₂ on q₂ and its reaction −φ₂ on q₁.
        const sa::Vec2 e = law.force(sa::Vec2(0.0, 1.0));
        QCOMPARE(e(1), law.torque(1.0));
        QCOMPARE(e(0), -e(1));
    }

    void noFrictionIsTheFrictionlessStepToTheBit() {
        sa::AnalyticPlant a(sa::ArmParams{}, sa::CoriolisForm::Correct);
        sa::AnalyticPlant b(sa::ArmParams{}, sa::CoriolisForm::Correct);
        b.setFriction({.viscous = 0.0, .coulomb = 0.0, .smoothing = 0.5});
        const sa::ArmState x0{sa::Vec2(0.3, -0.2), sa::Vec2(1.0, -2.0)};
        a.reset(x0);
        b.reset(x0);
        for (int k = 0; k < 100; ++k) {
            a.advance(sa::Vec2(1.0, -0.5), 1e-3);
            b.advance(sa::Vec2(1.0, -0.5), 1e-3);
        }
        QCOMPARE(b.state().q, a.state().q);
        QCOMPARE(b.state().dq, a.state().dq);
    }
};

QTEST_APPLESS_MAIN(TestFriction)
#include "test_friction.moc"
