// ArmModel against independent facts: symmetry and definiteness of M, the skew symmetry
// of dM/dt − 2C (docs/model.md §1), energy from the point masses' Cartesian motion, power balance.
#include <QTest>

#include <cmath>
#include <random>

#include <Eigen/Cholesky>

#include "Tolerance.h"
#include "dynamics/ArmModel.h"

namespace {

using sa::ArmModel;
using sa::ArmParams;
using sa::ArmState;
using sa::CoriolisForm;
using sa::Mat2;
using sa::Vec2;

// An arm with unequal parameters, so that swapped masses or lengths show.
ArmParams unequalArm() {
    return ArmParams{1.3, 0.7, 0.8, 1.2, 9.81};
}

// dM/dt along q̇ by a central difference: dM/dt = ∂M/∂q · q̇.
Mat2 inertiaRate(const ArmModel& m, const Vec2& q, const Vec2& dq) {
    const double eps = 1e-6;
    return (m.inertia(q + eps * dq) - m.inertia(q - eps * dq)) / (2.0 * eps);
}

// Energy of the two point masses from their Cartesian positions and velocities only.
double cartesianEnergy(const ArmModel& m, const ArmState& x) {
    const ArmParams& p = m.params();
    const double eps = 1e-6;
    const auto [e1, t1] = m.forwardKinematics(x.q + eps * x.dq);
    const auto [e0, t0] = m.forwardKinematics(x.q - eps * x.dq);
    const Vec2 v1 = (e1 - e0) / (2.0 * eps), v2 = (t1 - t0) / (2.0 * eps);
    const auto [elbow, tip] = m.forwardKinematics(x.q);
    return 0.5 * p.m1 * v1.squaredNorm() + 0.5 * p.m2 * v2.squaredNorm() +
           p.g * (p.m1 * elbow.y() + p.m2 * tip.y());
}

// dE/dt along the model's own motion under Γ, by central differences in time.
double energyRate(const ArmModel& m, const ArmState& x, const Vec2& torque) {
    const double h = 1e-6;
    const Vec2 ddq = m.acceleration(x, torque);
    const ArmState fwd{x.q + h * x.dq, x.dq + h * ddq};
    const ArmState bwd{x.q - h * x.dq, x.dq - h * ddq};
    return (m.energy(fwd) - m.energy(bwd)) / (2.0 * h);
}

}  // namespace

class TestArmModel : public QObject {
    Q_OBJECT
  private slots:
    void inertiaSymmetricPositiveDefinite() {
        const ArmModel m(unequalArm());
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> angle(-M_PI, M_PI);
        for (int i = 0; i < 200; ++i) {
            const Vec2 q(angle(rng), angle(rng));
            const Mat2 M = m.inertia(q);
            QCOMPARE(M(0, 1), M(1, 0));
            // Sylvester: a 2×2 symmetric matrix is PD iff M11 > 0 and det M > 0.
            QVERIFY(M(0, 0) > 0.0);
            QVERIFY(M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0) > 0.0);
        }
    }

    void fkMatchesThePaperGeometry() {
        const ArmModel m(unequalArm());
        const Vec2 q(0.4, -1.1);
        const auto [elbow, tip] = m.forwardKinematics(q);
        SA_COMPARE_NEAR(elbow.x(), 0.8 * std::sin(0.4), 1e-15);
        SA_COMPARE_NEAR(elbow.y(), 0.8 * std::cos(0.4), 1e-15);
        SA_COMPARE_NEAR(tip.x(), 0.8 * std::sin(0.4) + 1.2 * std::sin(-1.1), 1e-15);
        SA_COMPARE_NEAR(tip.y(), 0.8 * std::cos(0.4) + 1.2 * std::cos(-1.1), 1e-15);
    }

    void skewSymmetryHoldsForTheCorrectForm() {
        const ArmModel m(unequalArm(), CoriolisForm::Correct);
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> u(-3.0, 3.0);
        for (int i = 0; i < 200; ++i) {
            const Vec2 q(u(rng), u(rng)), dq(u(rng), u(rng));
            const Mat2 N = inertiaRate(m, q, dq) - 2.0 * m.coriolis(q, dq);
            // Central-difference error ~1e-12, rounding ~1e-10.
            QVERIFY2((N + N.transpose()).cwiseAbs().maxCoeff() < 1e-8, "dM/dt - 2C not skew");
        }
    }

    void skewSymmetryFailsForThePrintedForm() {
        const ArmModel m(unequalArm(), CoriolisForm::AsPrinted);
        const Vec2 q(0.2, 1.0), dq(1.5, -0.5);
        const Mat2 N = inertiaRate(m, q, dq) - 2.0 * m.coriolis(q, dq);
        // The printed C21 differs by −2a sin(q2 − q1) q̇1, so (N + Nᵀ)12 = 4a sin(q2 − q1) q̇1.
        const double a = 0.7 * 0.8 * 1.2;
        SA_COMPARE_NEAR((N + N.transpose())(0, 1), 4.0 * a * std::sin(1.0 - 0.2) * 1.5, 1e-7);
    }

    void energyEqualsThePointMassesEnergy() {
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(-3.0, 3.0);
        for (const ArmParams& p : {ArmParams{}, unequalArm()}) {
            const ArmModel m(p);
            for (int i = 0; i < 100; ++i) {
                const ArmState x{Vec2(u(rng), u(rng)), Vec2(u(rng), u(rng))};
                SA_COMPARE_NEAR(m.energy(x), cartesianEnergy(m, x), 1e-8);
            }
        }
    }

    void powerBalance() {
        // Along the correct dynamics dE/dt = q̇ᵀΓ; the printed form adds 2a sin(q2 − q1) q̇1² q̇2.
        const ArmModel good(unequalArm(), CoriolisForm::Correct);
        const ArmModel printed(unequalArm(), CoriolisForm::AsPrinted);
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(-3.0, 3.0);
        const double a = 0.7 * 0.8 * 1.2;
        for (int i = 0; i < 100; ++i) {
            const ArmState x{Vec2(u(rng), u(rng)), Vec2(u(rng), u(rng))};
            const Vec2 torque(4.0 * u(rng), 4.0 * u(rng));
            const double power = x.dq.dot(torque);
            SA_COMPARE_NEAR(energyRate(good, x, torque), power, 1e-6);
            const double gain = 2.0 * a * std::sin(x.q(1) - x.q(0)) * x.dq(0) * x.dq(0) * x.dq(1);
            SA_COMPARE_NEAR(energyRate(printed, x, torque), power + gain, 1e-6);
        }
    }

    void accelerationSolvesTheEquationOfMotion() {
        // The hot path's written-out q̈ against M(q) q̈ = Γ − C(q, q̇) q̇ − G(q) solved by
        // Eigen from inertia(), coriolis() and gravity(), for both Coriolis forms.
        for (CoriolisForm form : {CoriolisForm::Correct, CoriolisForm::AsPrinted}) {
            const ArmModel m(unequalArm(), form);
            std::mt19937 rng(11);
            std::uniform_real_distribution<double> u(-4.0, 4.0);
            for (int i = 0; i < 200; ++i) {
                const ArmState x{Vec2(u(rng), u(rng)), Vec2(3.0 * u(rng), 3.0 * u(rng))};
                const Vec2 torque(5.0 * u(rng), 5.0 * u(rng));
                const Vec2 rhs = torque - m.coriolis(x.q, x.dq) * x.dq - m.gravity(x.q);
                const Vec2 want = m.inertia(x.q).ldlt().solve(rhs);
                const Vec2 got = m.acceleration(x, torque);
                for (int j = 0; j < 2; ++j)
                    SA_COMPARE_NEAR(got(j), want(j), 1e-12 * (1.0 + want.cwiseAbs().maxCoeff()));
            }
        }
    }
};

QTEST_APPLESS_MAIN(TestArmModel)
#include "test_arm_model.moc"
