// The RK4 plants: energy conservation with zero torque for the correct model, energy gain
// for the paper's printed equations (docs/model.md §1), no allocation per step, reset and setArm.
#include <QTest>

#include <stdexcept>
#include <vector>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "AllocationCounter.h"
#include "Tolerance.h"
#include "dynamics/AnalyticPlant.h"

namespace {

using sa::AnalyticPlant;
using sa::ArmModel;
using sa::ArmParams;
using sa::ArmState;
using sa::CoriolisForm;
using sa::Vec2;

constexpr double kDt = 1e-3;  // the control period used throughout, s

// Largest |E(t) − E0| / |E0| over `seconds` of free motion (V = 0 with both links horizontal).
double relativeEnergyDrift(AnalyticPlant& plant, const ArmState& x0, double seconds) {
    const ArmModel& m = plant.model();
    plant.reset(x0);
    const double e0 = m.energy(x0);
    double worst = 0.0;
    const int steps = static_cast<int>(std::lround(seconds / kDt));
    for (int k = 0; k < steps; ++k) {
        plant.advance(Vec2::Zero(), kDt);
        worst = std::max(worst, std::abs(m.energy(plant.state()) - e0) / std::abs(e0));
    }
    return worst;
}

}  // namespace

class TestAnalyticPlant : public QObject {
    Q_OBJECT
  private slots:
    void energyConservedFromRest() {
        // dt = 1 ms, 10 substeps (h = 0.1 ms), 10 s. Measured: 1.5e-13.
        AnalyticPlant plant(ArmParams{}, CoriolisForm::Correct, 10);
        const double drift = relativeEnergyDrift(plant, {Vec2(1.0, 1.5), Vec2::Zero()}, 10.0);
        QVERIFY2(drift < 1e-8, std::to_string(drift).c_str());
    }

    void energyConservedFromAMovingStart() {
        // dt = 1 ms, 10 substeps, 10 s, from q = (1, 1.5), q̇ = (1, −2). Measured: 7.0e-13.
        AnalyticPlant plant(ArmParams{}, CoriolisForm::Correct, 10);
        const double drift = relativeEnergyDrift(plant, {Vec2(1.0, 1.5), Vec2(1.0, -2.0)}, 10.0);
        QVERIFY2(drift < 1e-8, std::to_string(drift).c_str());
    }

    void paperEquationsGainEnergy() {
        // The printed C21 sign makes an unforced arm gain energy (docs/model.md §1). From rest at
        // q = (1, 1.5), dt = 1 ms, 10 substeps: E0 = 11.28 J; measured max E = 60.2 J at
        // t = 8.1 s (finite). The correct form holds E to 1e-13 over the same run.
        AnalyticPlant plant(ArmParams{}, CoriolisForm::AsPrinted, 10);
        const ArmModel& m = plant.model();
        const ArmState x0{Vec2(1.0, 1.5), Vec2::Zero()};
        plant.reset(x0);
        const double e0 = m.energy(x0);
        double peak = e0;
        bool blewUp = false;
        for (int k = 0; k < 10000 && !blewUp; ++k) {
            plant.advance(Vec2::Zero(), kDt);
            const double e = m.energy(plant.state());
            blewUp = !std::isfinite(e);
            peak = std::max(peak, e);
        }
        QVERIFY2(blewUp || peak > 4.0 * e0, std::to_string(peak).c_str());
    }

    void noAllocationPerStep() {
        AnalyticPlant plant(ArmParams{}, CoriolisForm::Correct, 10);
        plant.reset({Vec2(0.1, 0.3), Vec2::Zero()});
        const long before = sa::test::allocationCount();
        for (int k = 0; k < 1000; ++k) plant.advance(Vec2(0.5, -0.2), kDt);
        QCOMPARE(sa::test::allocationCount() - before, 0L);
        // The counter does count: one new, one allocation.
        const long beforeProbe = sa::test::allocationCount();
        auto* probe = new double(1.0);
        const long afterProbe = sa::test::allocationCount();
        delete probe;
        QCOMPARE(afterProbe - beforeProbe, 1L);
    }

    void rk4IsFourthOrder() {
        // Halving h divides the error by ~16. Reference: h = 1e-5 s.
        const ArmState x0{Vec2(0.1, 0.3), Vec2(0.5, 0.0)};
        const auto run = [&](int substeps) {
            AnalyticPlant p(ArmParams{}, CoriolisForm::Correct, substeps);
            p.reset(x0);
            for (int k = 0; k < 1000; ++k) p.advance(Vec2(0.3, -0.1), kDt);
            return p.state().q;
        };
        const Vec2 ref = run(100);
        const double e1 = (run(1) - ref).norm(), e2 = (run(2) - ref).norm();
        QVERIFY2(e1 / e2 > 12.0 && e1 / e2 < 20.0, std::to_string(e1 / e2).c_str());
    }

    void resetPlacesTheArm() {
        AnalyticPlant plant(ArmParams{}, CoriolisForm::Correct, 2);
        const ArmState x0{Vec2(0.1, 0.3), Vec2(0.2, -0.4)};
        plant.reset(x0);
        for (int k = 0; k < 100; ++k) plant.advance(Vec2(1.0, 0.5), kDt);
        const ArmState after = plant.state();
        plant.reset(x0);
        QCOMPARE(plant.state().q, x0.q);
        QCOMPARE(plant.state().dq, x0.dq);
        for (int k = 0; k < 100; ++k) plant.advance(Vec2(1.0, 0.5), kDt);
        QCOMPARE(plant.state().q, after.q);
        QCOMPARE(plant.state().dq, after.dq);
    }

    void setArmKeepsTheStateAndChangesTheDynamics() {
        AnalyticPlant plant(ArmParams{}, CoriolisForm::Correct, 1);
        plant.reset({Vec2(0.1, 0.3), Vec2::Zero()});
        for (int k = 0; k < 50; ++k) plant.advance(Vec2::Zero(), kDt);
        const ArmState x = plant.state();
        const ArmParams heavier{1.1, 1.1, 1.0, 1.0, 9.8};
        plant.setArm(heavier);
        QCOMPARE(plant.state().q, x.q);
        QCOMPARE(plant.state().dq, x.dq);
        QCOMPARE(plant.model().params().m1, 1.1);
        QVERIFY(plant.model().coriolisForm() == CoriolisForm::Correct);
        // One more step follows the new model: compare with a fresh plant at x.
        AnalyticPlant fresh(heavier, CoriolisForm::Correct, 1);
        fresh.reset(x);
        plant.advance(Vec2(2.0, 0.0), kDt);
        fresh.advance(Vec2(2.0, 0.0), kDt);
        QCOMPARE(plant.state().q, fresh.state().q);
    }

    void aLoadedStateContinuesBitForBit() {
        sa::AnalyticPlant a(sa::ArmParams{}, sa::CoriolisForm::Correct, 3);
        a.reset({sa::Vec2(0.1, 0.3), sa::Vec2(0.5, -0.5)});
        for (int k = 0; k < 137; ++k) a.advance(sa::Vec2(0.7, -0.2), 1e-3);
        const std::vector<double> saved = a.saveState();
        QVERIFY(saved == (std::vector<double>{a.state().q(0), a.state().q(1), a.state().dq(0),
                                              a.state().dq(1)}));
        sa::AnalyticPlant b(sa::ArmParams{}, sa::CoriolisForm::Correct, 3);
        b.loadState(saved);
        for (int k = 0; k < 300; ++k) {
            a.advance(sa::Vec2(0.7, -0.2), 1e-3);
            b.advance(sa::Vec2(0.7, -0.2), 1e-3);
        }
        QVERIFY(a.saveState() == b.saveState());
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, b.loadState(std::vector<double>(3)));
    }

    void names() {
        const auto qs = [](std::string_view s) {
            return QString::fromUtf8(s.data(), qsizetype(s.size()));
        };
        QCOMPARE(qs(AnalyticPlant(ArmParams{}, CoriolisForm::Correct).name()), QString("analytic"));
        QCOMPARE(qs(AnalyticPlant(ArmParams{}, CoriolisForm::AsPrinted).name()),
                 QString("paper (as printed)"));
    }
};

QTEST_APPLESS_MAIN(TestAnalyticPlant)
#include "test_analytic_plant.moc"
