// Joint friction against the energy it must take: a free swing of the analytic plant loses
// exactly ∫ Σ φⱼ ωⱼ dt (to the integrator's accuracy), the Bullet plant loses the same within
// its first-order error, friction is of the joints' own rates, and none is none.
#include <QTest>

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
    return sa::jointFriction(f, w1) * w1 + sa::jointFriction(f, w2) * w2;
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

    void frictionActsOnTheJointsOwnRates() {
        // Both links turning together at ω: the elbow does not turn (ω₂ = 0), so only the
        // shoulder's friction −b ω acts, on q₁ alone: Γ_f = (−b ω, 0).
        const sa::FrictionParams f{.viscous = 0.5, .coulomb = 0.25, .smoothing = 0.01};
        const sa::Vec2 g = sa::frictionForce(f, sa::Vec2(2.0, 2.0));
        SA_COMPARE_NEAR(g(0), -0.5 * 2.0 - 0.25 * 2.0 / std::sqrt(4.0 + 1e-4), 1e-15);
        QCOMPARE(g(1), 0.0);
        // The elbow alone: φ₂ on q₂ and its reaction −φ₂ on q₁.
        const sa::Vec2 e = sa::frictionForce(f, sa::Vec2(0.0, 1.0));
        QCOMPARE(e(1), sa::jointFriction(f, 1.0));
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
