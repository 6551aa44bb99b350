// Bullet and analytic plants under the same closed loop: the requirement is
// max |Δq| < 1e-3 rad over 10 s of tracking the paper's sine at 1 kHz.
#include <QTest>

#include <cmath>

#include "Tolerance.h"
#include "sim/Simulation.h"

namespace {

constexpr double kRequired = 1e-3;  // rad
// Bullet substeps per 1 ms control period that the requirement needs. Measured with this
// test, which prints the error for 1, 2, 4 and 8 substeps: about 2.6e-4, 1.3e-4, 6.6e-5,
// 3.3e-5 rad, so one substep (the default) already meets it with a margin of 4; the
// closed loop corrects most of semi-implicit Euler's drift (docs/model.md §2: ~9e-3 rad open loop).
constexpr int kBulletSubsteps = 1;

// The paper's case (nftsmc-t2, 10 % uncertainty, disturbance) for 10 s at 1 kHz.
sa::Scenario papersCase(sa::PlantKind kind, int substeps) {
    sa::Scenario s;
    s.loop.duration = 10.0;
    s.loop.rate = 1000.0;
    s.plant.kind = kind;
    s.plant.substeps = substeps;
    return s;
}

// Largest |q_bullet − q_analytic| over both joints and every sample.
double maxDeviation(const sa::Simulation& a, const sa::Simulation& b) {
    const auto& va = a.recorder().samples();
    const auto& vb = b.recorder().samples();
    double worst = 0.0;
    for (std::size_t k = 0; k < std::min(va.size(), vb.size()); ++k)
        for (int j = 0; j < 2; ++j) worst = std::max(worst, std::abs(va[k].q[j] - vb[k].q[j]));
    return worst;
}

}  // namespace

class TestPlantAgreement : public QObject {
    Q_OBJECT
  private slots:
    void bulletMatchesAnalyticInClosedLoop() {
        // RK4 at 1 ms is the reference; 4 substeps move it by far less than the requirement.
        sa::Simulation analytic(papersCase(sa::PlantKind::Analytic, 4));
        QVERIFY(analytic.runToEnd() == sa::RunStatus::Finished);
        sa::Simulation rk4coarse(papersCase(sa::PlantKind::Analytic, 1));
        rk4coarse.runToEnd();
        qInfo("analytic substeps 1 vs 4: max |dq| = %.3e rad", maxDeviation(rk4coarse, analytic));

        double chosen = -1.0, first = 0.0, last = 0.0;
        for (int n : {1, 2, 4, 8}) {
            sa::Simulation bullet(papersCase(sa::PlantKind::Bullet, n));
            QVERIFY(bullet.runToEnd() == sa::RunStatus::Finished);
            QCOMPARE(bullet.recorder().samples().size(), analytic.recorder().samples().size());
            const double d = maxDeviation(bullet, analytic);
            qInfo("bullet substeps %d vs analytic: max |dq| over 10 s = %.3e rad", n, d);
            if (n == kBulletSubsteps) chosen = d;
            if (n == 1) first = d;
            last = d;
        }
        // Semi-implicit Euler is first order: 8 substeps cut the gap about 8-fold. Were the
        // gap a modelling difference (a wrong joint mapping, damping), it would not shrink.
        QVERIFY2(last < first / 4.0,
                 (std::to_string(first) + " -> " + std::to_string(last)).c_str());
        QVERIFY(chosen >= 0.0);
        QVERIFY2(chosen < kRequired, (std::to_string(kBulletSubsteps) +
                                      " Bullet substeps: max |dq| = " + std::to_string(chosen))
                                         .c_str());
    }
};

QTEST_APPLESS_MAIN(TestPlantAgreement)
#include "test_plant_agreement.moc"
