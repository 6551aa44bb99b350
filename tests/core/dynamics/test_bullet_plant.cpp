// The Bullet plant against the analytic model: its articulated-body dynamics without the
// integrator, its first-order open-loop error, its energy drift; reset, setArm, uncertainty.
#include <QTest>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "Tolerance.h"
#include "dynamics/AnalyticPlant.h"
#include "dynamics/BulletPlant.h"

namespace {

using sa::AnalyticPlant;
using sa::ArmModel;
using sa::ArmParams;
using sa::ArmState;
using sa::BulletPlant;
using sa::CoriolisForm;
using sa::Vec2;

constexpr double kDt = 1e-3;  // the control period used throughout, s

// Free motion from rest at q = (0.1, 0.3) for 1 s: largest joint-angle error of the Bullet
// plant with `substeps` against RK4 at h = 0.1 ms (itself accurate to ~1e-11 rad here).
double openLoopError(int substeps) {
    const ArmState x0{Vec2(0.1, 0.3), Vec2::Zero()};
    BulletPlant bullet(ArmParams{}, substeps);
    AnalyticPlant reference(ArmParams{}, CoriolisForm::Correct, 10);
    bullet.reset(x0);
    reference.reset(x0);
    for (int k = 0; k < 1000; ++k) {
        bullet.advance(Vec2::Zero(), kDt);
        reference.advance(Vec2::Zero(), kDt);
    }
    return (bullet.state().q - reference.state().q).cwiseAbs().maxCoeff();
}

// Largest |E(t) − E0| / |E0| of the Bullet plant over 10 s of free motion from x0.
double relativeEnergyDrift(int substeps, const ArmState& x0) {
    BulletPlant plant(ArmParams{}, substeps);
    const ArmModel m(ArmParams{});
    plant.reset(x0);
    const double e0 = m.energy(x0);
    double worst = 0.0;
    for (int k = 0; k < 10000; ++k) {
        plant.advance(Vec2::Zero(), kDt);
        worst = std::max(worst, std::abs(m.energy(plant.state()) - e0) / std::abs(e0));
    }
    return worst;
}

void compareAccelerations(BulletPlant& plant, const ArmModel& model, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int i = 0; i < 500; ++i) {
        const ArmState x{Vec2(2.0 * u(rng), 2.0 * u(rng)), Vec2(u(rng), u(rng))};
        const Vec2 torque(10.0 * u(rng), 10.0 * u(rng));
        const Vec2 bullet = plant.articulatedAcceleration(x, torque);
        const Vec2 exact = model.acceleration(x, torque);
        const double tol = 1e-9 * (1.0 + exact.cwiseAbs().maxCoeff());
        SA_COMPARE_NEAR(bullet(0), exact(0), tol);
        SA_COMPARE_NEAR(bullet(1), exact(1), tol);
    }
}

}  // namespace

class TestBulletPlant : public QObject {
    Q_OBJECT
  private slots:
    void dynamicsMatchTheAnalyticModel() {
        // Featherstone's algorithm on the multibody against M⁻¹(Γ − Cq̇ − G): this checks the
        // link geometry, the rotation sense, gravity and the torque and angle mappings.
        // Measured: max relative difference 3e-12 (the 1e-12 kg·m² point inertia).
        std::mt19937 rng(2024);
        BulletPlant paperArm(ArmParams{}, 1);
        compareAccelerations(paperArm, ArmModel(ArmParams{}), rng);
        const ArmParams unequal{1.3, 0.7, 0.8, 1.2, 9.81};
        BulletPlant other(unequal, 1);
        compareAccelerations(other, ArmModel(unequal), rng);
    }

    void massesSitWhereTheModelPutsThem() {
        // The rotation sense: tip 1 at (l1 sin q1, l1 cos q1), y up. A mirrored joint axis gives
        // the same joint-space dynamics, so only the Cartesian positions can tell.
        const ArmParams unequal{1.3, 0.7, 0.8, 1.2, 9.81};
        BulletPlant plant(unequal, 1);
        const ArmModel model(unequal);
        plant.reset({Vec2(0.2, 0.3), Vec2(1.0, -2.0)});
        for (int k = 0; k < 300; ++k) {
            plant.advance(Vec2(0.5, -0.3), kDt);
            const auto [elbow, tip] = plant.massPositions();
            const auto [elbowExact, tipExact] = model.forwardKinematics(plant.state().q);
            SA_COMPARE_NEAR(elbow.x(), elbowExact.x(), 1e-12);
            SA_COMPARE_NEAR(elbow.y(), elbowExact.y(), 1e-12);
            SA_COMPARE_NEAR(tip.x(), tipExact.x(), 1e-12);
            SA_COMPARE_NEAR(tip.y(), tipExact.y(), 1e-12);
        }
    }

    void accelerationQueryLeavesTheStateAlone() {
        BulletPlant plant(ArmParams{}, 1);
        const ArmState x0{Vec2(0.1, 0.3), Vec2(0.2, 0.1)};
        plant.reset(x0);
        (void)plant.articulatedAcceleration({Vec2(2.0, -1.0), Vec2(3.0, 3.0)}, Vec2(5.0, 5.0));
        SA_COMPARE_NEAR(plant.state().q(1), 0.3, 1e-15);
        SA_COMPARE_NEAR(plant.state().dq(1), 0.1, 1e-15);
        // No torque left behind: the next step matches a fresh plant's.
        BulletPlant fresh(ArmParams{}, 1);
        fresh.reset(x0);
        plant.advance(Vec2::Zero(), kDt);
        fresh.advance(Vec2::Zero(), kDt);
        QCOMPARE(plant.state().q(0), fresh.state().q(0));
        QCOMPARE(plant.state().dq(1), fresh.state().dq(1));
    }

    void openLoopErrorIsFirstOrder() {
        // Semi-implicit Euler (docs/model.md §2). Measured: 8.27e-3 rad (1 substep), 4.14e-3 (2),
        // 2.07e-3 (4), 8.29e-4 (10).
        const double e1 = openLoopError(1), e2 = openLoopError(2), e10 = openLoopError(10);
        QVERIFY2(e1 > 7e-3 && e1 < 1e-2, std::to_string(e1).c_str());
        QVERIFY2(e1 / e2 > 1.8 && e1 / e2 < 2.2, std::to_string(e1 / e2).c_str());
        QVERIFY2(e1 / e10 > 9.0 && e1 / e10 < 11.0, std::to_string(e1 / e10).c_str());
    }

    void energyDriftIsBounded() {
        // Zero torque, 10 s at dt = 1 ms; drift relative to E0 (V = 0 with links horizontal).
        // Measured, from rest at q = (1, 1.5) / from q̇ = (1, −2):
        //   1 substep: 7.0 % / 10.1 %;  10 substeps: 0.69 % / 1.26 %.
        const ArmState rest{Vec2(1.0, 1.5), Vec2::Zero()};
        const ArmState moving{Vec2(1.0, 1.5), Vec2(1.0, -2.0)};
        const double r10 = relativeEnergyDrift(10, rest), m10 = relativeEnergyDrift(10, moving);
        QVERIFY2(r10 < 0.01, std::to_string(r10).c_str());
        QVERIFY2(m10 < 0.02, std::to_string(m10).c_str());
        const double r1 = relativeEnergyDrift(1, rest), m1 = relativeEnergyDrift(1, moving);
        QVERIFY2(r1 < 0.10, std::to_string(r1).c_str());
        QVERIFY2(m1 < 0.15, std::to_string(m1).c_str());
    }

    void bulletRK4IsAccurate() {
        // btMultiBody::useRK4Integration. Measured at 1 ms, from rest at q = (0.1, 0.3), 1 s:
        // 3.0e-11 rad against our RK4 at 0.1 ms (the 1e-12 point inertia sets a ~5e-12 floor);
        // energy drift over 10 s from q̇ = (1, −2): 7.5e-9, the same as our RK4 at 1 ms.
        const ArmState x0{Vec2(0.1, 0.3), Vec2::Zero()};
        BulletPlant bullet(ArmParams{}, 1, true);
        AnalyticPlant reference(ArmParams{}, CoriolisForm::Correct, 10);
        QVERIFY(bullet.usesRK4());
        bullet.reset(x0);
        reference.reset(x0);
        for (int k = 0; k < 1000; ++k) {
            bullet.advance(Vec2(0.2, -0.1), kDt);
            reference.advance(Vec2(0.2, -0.1), kDt);
        }
        const double err = (bullet.state().q - reference.state().q).cwiseAbs().maxCoeff();
        QVERIFY2(err < 1e-9, std::to_string(err).c_str());

        BulletPlant free(ArmParams{}, 1, true);
        const ArmModel m(ArmParams{});
        const ArmState moving{Vec2(1.0, 1.5), Vec2(1.0, -2.0)};
        free.reset(moving);
        double worst = 0.0;
        for (int k = 0; k < 10000; ++k) {
            free.advance(Vec2::Zero(), kDt);
            worst = std::max(worst, std::abs(m.energy(free.state()) - m.energy(moving)));
        }
        QVERIFY2(worst / m.energy(moving) < 1e-7, std::to_string(worst).c_str());
        // setArm keeps the integrator choice.
        free.setArm(ArmParams{1.1, 1.1, 1.0, 1.0, 9.8});
        QVERIFY(free.usesRK4());
    }

    void resetPlacesTheArm() {
        BulletPlant plant(ArmParams{}, 2);
        const ArmState x0{Vec2(0.1, 0.3), Vec2(0.2, -0.4)};
        plant.reset(x0);
        SA_COMPARE_NEAR(plant.state().q(0), 0.1, 1e-15);
        SA_COMPARE_NEAR(plant.state().q(1), 0.3, 1e-15);
        SA_COMPARE_NEAR(plant.state().dq(0), 0.2, 1e-15);
        SA_COMPARE_NEAR(plant.state().dq(1), -0.4, 1e-15);
        for (int k = 0; k < 100; ++k) plant.advance(Vec2(1.0, 0.5), kDt);
        const ArmState after = plant.state();
        plant.reset(x0);
        for (int k = 0; k < 100; ++k) plant.advance(Vec2(1.0, 0.5), kDt);
        SA_COMPARE_NEAR(plant.state().q(0), after.q(0), 1e-14);
        SA_COMPARE_NEAR(plant.state().q(1), after.q(1), 1e-14);
        SA_COMPARE_NEAR(plant.state().dq(1), after.dq(1), 1e-14);
    }

    void setArmKeepsTheStateAndChangesTheDynamics() {
        BulletPlant plant(ArmParams{}, 1);
        plant.reset({Vec2(0.1, 0.3), Vec2(0.5, -0.5)});
        for (int k = 0; k < 50; ++k) plant.advance(Vec2::Zero(), kDt);
        const ArmState x = plant.state();
        const ArmParams other{1.5, 0.5, 1.2, 0.9, 9.8};
        plant.setArm(other);
        QCOMPARE(plant.arm().m2, 0.5);
        SA_COMPARE_NEAR(plant.state().q(0), x.q(0), 1e-15);
        SA_COMPARE_NEAR(plant.state().q(1), x.q(1), 1e-15);
        SA_COMPARE_NEAR(plant.state().dq(0), x.dq(0), 1e-15);
        SA_COMPARE_NEAR(plant.state().dq(1), x.dq(1), 1e-15);
        std::mt19937 rng(9);
        compareAccelerations(plant, ArmModel(other), rng);
    }

    void theDirectStepIsTheWorlds() {
        // advance() steps the multibody itself; the world's whole stepSimulation, taken by a
        // twin plant, must give the same numbers to the last bit: under torques that change
        // every step, from rest and from a fast swing, with one and with three substeps, with
        // perturbed masses, and after setArm rebuilt the multibody mid-run.
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> torque(-40.0, 40.0);
        const ArmParams heavy = sa::perturbed(ArmParams{}, sa::UncertaintyParams{25.0, false});
        for (const int substeps : {1, 3}) {
            for (const ArmState& x0 : {ArmState{Vec2(0.1, 0.3), Vec2::Zero()},
                                       ArmState{Vec2(-2.0, 1.5), Vec2(6.0, -9.0)}}) {
                BulletPlant direct(heavy, substeps), world(heavy, substeps);
                direct.reset(x0);
                world.reset(x0);
                for (int k = 0; k < 4000; ++k) {
                    if (k == 2500) {
                        direct.setArm(ArmParams{});
                        world.setArm(ArmParams{});
                    }
                    const Vec2 tau(torque(rng), torque(rng));
                    direct.advance(tau, kDt);
                    world.advanceThroughWorld(tau, kDt);
                    QVERIFY2(direct.saveState() == world.saveState(),
                             ("step " + std::to_string(k)).c_str());
                }
                QVERIFY(direct.massPositions() == world.massPositions());
            }
        }
    }

    void aLoadedStateContinuesBitForBit() {
        // Bullet's own numbers go in and out unchanged, and the world goes on from them as
        // it would have: in a fresh plant, and in the same plant after setArm rebuilt it.
        for (const bool rk4 : {false, true}) {
            BulletPlant a(ArmParams{}, 2, rk4);
            a.reset({Vec2(0.1, 0.3), Vec2(0.5, -0.5)});
            const Vec2 tau(0.7, -0.2);
            for (int k = 0; k < 137; ++k) a.advance(tau, kDt);
            const std::vector<double> saved = a.saveState();
            QCOMPARE(saved.size(), BulletPlant::kSavedNumbers);

            BulletPlant b(ArmParams{}, 2, rk4);
            b.loadState(saved);
            QVERIFY(b.saveState() == saved);
            // Rebuilt with the same arm before every step, a goes on exactly as b: the
            // absolute angles would lose θ2's last bit now and then (θ2 ≠ (θ1 + θ2) − θ1).
            for (int k = 0; k < 300; ++k) {
                a.setArm(ArmParams{});
                a.advance(tau, kDt);
                b.advance(tau, kDt);
                QVERIFY2(a.saveState() == b.saveState(), ("step " + std::to_string(k)).c_str());
            }
        }
        BulletPlant p(ArmParams{}, 1);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, p.loadState(std::vector<double>(4)));
    }

    void uncertaintyScalesTheMasses() {
        // perturbed() scales both masses by 1 + Δ/100, so M, C and G scale by the same factor
        // (docs/model.md §1); the Bullet arm built from them follows the perturbed model.
        const ArmParams nominal{};
        const ArmParams p = sa::perturbed(nominal, sa::UncertaintyParams{10.0, false});
        SA_COMPARE_NEAR(p.m1, 1.1, 1e-15);
        SA_COMPARE_NEAR(p.m2, 1.1, 1e-15);
        QCOMPARE(p.l1, 1.0);
        QCOMPARE(p.l2, 1.0);
        const ArmModel m0(nominal), m(p);
        const Vec2 q(0.4, 1.3), dq(0.7, -1.1);
        QVERIFY((m.inertia(q) - 1.1 * m0.inertia(q)).cwiseAbs().maxCoeff() < 1e-14);
        QVERIFY((m.coriolis(q, dq) - 1.1 * m0.coriolis(q, dq)).cwiseAbs().maxCoeff() < 1e-14);
        QVERIFY((m.gravity(q) - 1.1 * m0.gravity(q)).cwiseAbs().maxCoeff() < 1e-14);
        const ArmParams longer = sa::perturbed(nominal, sa::UncertaintyParams{-20.0, true});
        SA_COMPARE_NEAR(longer.m1, 0.8, 1e-15);
        SA_COMPARE_NEAR(longer.l2, 0.8, 1e-15);
        BulletPlant plant(p, 1);
        std::mt19937 rng(4);
        compareAccelerations(plant, m, rng);
    }

    void torqueReachesTheRightJoint() {
        // At the upright rest pose G = 0 and C = 0: q̈ = M⁻¹Γ exactly. A torque on joint 2 only
        // (absolute coordinates) must not be mistaken for a relative-joint torque.
        BulletPlant plant(ArmParams{}, 1);
        const ArmState upright{};
        const Vec2 qdd = plant.articulatedAcceleration(upright, Vec2(0.0, 1.0));
        // M = [[2, 1], [1, 1]], M⁻¹ = [[1, −1], [−1, 2]].
        SA_COMPARE_NEAR(qdd(0), -1.0, 1e-11);
        SA_COMPARE_NEAR(qdd(1), 2.0, 1e-11);
    }

    void name() {
        const std::string_view n = BulletPlant(ArmParams{}).name();
        QCOMPARE(QString::fromUtf8(n.data(), qsizetype(n.size())), QString("bullet"));
        const std::string_view r = BulletPlant(ArmParams{}, 1, true).name();
        QCOMPARE(QString::fromUtf8(r.data(), qsizetype(r.size())), QString("bullet (RK4)"));
    }
};

QTEST_APPLESS_MAIN(TestBulletPlant)
#include "test_bullet_plant.moc"
