// The adaptive model-free fsmc (docs/model.md §7): it reads no nominal model, it learns
// (tracking converges, parameters stay in their projection boxes, and frozen adaptation
// is far worse), and its parameters are state that reset() clears and a live gain change
// keeps.
#include <QTest>

#include <cmath>
#include <cstring>

#include "Tolerance.h"
#include "control/Fsmc.h"
#include "control/Sta.h"
#include "sim/Simulation.h"

namespace {

sa::Scenario paperCase(sa::ControllerKind kind, double duration) {
    sa::Scenario s;
    s.plant.kind = sa::PlantKind::Analytic;
    s.loop.duration = duration;
    s.control.controller.kind = kind;
    return s;
}

bool sameSamples(const std::vector<sa::Sample>& a, const std::vector<sa::Sample>& b) {
    return a.size() == b.size() &&
           std::memcmp(a.data(), b.data(), a.size() * sizeof(sa::Sample)) == 0;
}

/// The plant "masses 1.1 kg" reached two ways: nominal 1 kg + 10 %, or nominal 1.1 kg + 0 %.
std::pair<sa::Scenario, sa::Scenario> samePlantTwoWays(sa::ControllerKind kind) {
    sa::Scenario a = paperCase(kind, 5.0);
    a.uncertainty.percent = 10.0;
    sa::Scenario b = a;
    b.arm.m1 = 1.1;
    b.arm.m2 = 1.1;
    b.uncertainty.percent = 0.0;
    return {a, b};
}

std::vector<sa::Sample> run(const sa::Scenario& s) {
    sa::Simulation sim(s);
    sim.runToEnd();
    return sim.recorder().samples();
}

double rms(const std::vector<sa::Sample>& v, double from, double to, int j) {
    double sum = 0.0;
    long n = 0;
    for (const sa::Sample& x : v) {
        if (x.t < from || x.t >= to) continue;
        sum += x.e[static_cast<std::size_t>(j)] * x.e[static_cast<std::size_t>(j)];
        ++n;
    }
    return std::sqrt(sum / static_cast<double>(n));
}

const sa::Fsmc& fsmcOf(const sa::Simulation& sim) {
    return dynamic_cast<const sa::Fsmc&>(sim.controller());
}

}  // namespace

class TestFsmc : public QObject {
    Q_OBJECT
  private slots:
    void modelFreeMeansModelFree() {
        const auto [fa, fb] = samePlantTwoWays(sa::ControllerKind::Fsmc);
        // The plants are the same to the bit (1.0 × (1 + 0.1) is the double 1.1) ...
        QVERIFY(sa::perturbed(fa.arm, fa.uncertainty) == sa::perturbed(fb.arm, fb.uncertainty));
        // ... so a law that reads no model runs the same, bit for bit,
        QVERIFY(sameSamples(run(fa), run(fb)));
        // while a model-based law sees two different nominal models.
        const auto [sa_, sb] = samePlantTwoWays(sa::ControllerKind::Smc);
        QVERIFY(!sameSamples(run(sa_), run(sb)));
        const auto [ta, tb] = samePlantTwoWays(sa::ControllerKind::Sta);
        QVERIFY(!sameSamples(run(ta), run(tb)));
    }
    void learnsOnTheNominalPlantWithinItsBounds() {
        sa::Scenario s = paperCase(sa::ControllerKind::Fsmc, 60.0);
        s.uncertainty.percent = 0.0;
        s.disturbance.amplitude = 0.0;
        sa::Simulation sim(s);
        const sa::FsmcParams& b = s.control.fsmc;
        double worstF = 0.0, lowG = 1e300, highG = 0.0, highK = 0.0, lowK = 1e300;
        while (!sim.finished()) {
            sim.step();
            if (sim.stepCount() % 50 != 0) continue;
            for (const sa::Fsmc::Joint& j : fsmcOf(sim).parameters()) {
                for (double v : j.thetaF) worstF = std::max(worstF, std::abs(v));
                for (double v : j.thetaG) {
                    lowG = std::min(lowG, v);
                    highG = std::max(highG, v);
                }
                lowK = std::min(lowK, j.k);
                highK = std::max(highK, j.k);
            }
        }
        QVERIFY(sim.status() == sa::RunStatus::Finished);
        const auto& v = sim.recorder().samples();
        std::printf(
            "fsmc nominal: rms first 10 s (%.4f, %.4f), last 10 s (%.5f, %.5f) rad; "
            "max|θ_f| %.2f, θ_g in [%.3f, %.3f], K̂ in [%.3f, %.3f]\n",
            rms(v, 0, 10, 0), rms(v, 0, 10, 1), rms(v, 50, 60, 0), rms(v, 50, 60, 1), worstF, lowG,
            highG, lowK, highK);
        for (int j = 0; j < 2; ++j) {
            QVERIFY(rms(v, 50, 60, j) < 0.1 * rms(v, 0, 10, j));  // the error converges
            QVERIFY(rms(v, 50, 60, j) < 1e-3);
        }
        QVERIFY(worstF <= b.fMax);
        QVERIFY(lowG >= b.gMin && highG <= b.gMax);
        QVERIFY(lowK >= 0.0 && highK <= b.kMax);
        QVERIFY(worstF > 1.0 && highK > 0.0);  // the parameters did move
        // Frozen adaptation: the same law with every rate 0 cannot even hold gravity.
        sa::Scenario frozen = s;
        frozen.control.fsmc.gammaF = frozen.control.fsmc.gammaG = frozen.control.fsmc.gammaK = 0.0;
        const auto w = run(frozen);
        std::printf("fsmc nominal, 60 s: rms adaptive (%.5f, %.5f), frozen (%.4f, %.4f) rad\n",
                    rms(v, 0, 60, 0), rms(v, 0, 60, 1), rms(w, 0, 60, 0), rms(w, 0, 60, 1));
        for (int j = 0; j < 2; ++j) QVERIFY(rms(w, 0, 60, j) > 10.0 * rms(v, 0, 60, j));
    }
    void resetClearsTheParameters() {
        sa::Simulation sim(paperCase(sa::ControllerKind::Fsmc, 2.0));
        const sa::Vec2 neutral = sim.controller().stateNorm();
        SA_COMPARE_NEAR(neutral(0), 5.0 * sim.scenario().control.fsmc.g0, 1e-12);  // ‖θ_g‖ = 5 g₀
        sim.runToEnd();
        QVERIFY((sim.controller().stateNorm() - neutral).norm() > 1.0);
        sim.reset();
        QCOMPARE(sim.controller().stateNorm()(0), neutral(0));
        QCOMPARE(sim.controller().stateNorm()(1), neutral(1));
        for (const sa::Fsmc::Joint& j : fsmcOf(sim).parameters()) {
            for (double v : j.thetaF) QCOMPARE(v, 0.0);
            QCOMPARE(j.k, 0.0);
        }
        // An initial θ_g outside its box starts projected onto it.
        sa::Scenario high = paperCase(sa::ControllerKind::Fsmc, 1.0);
        high.control.fsmc.g0 = 7.0;
        high.control.fsmc.gMax = 5.0;
        const sa::Simulation projected(high);
        for (const sa::Fsmc::Joint& j : fsmcOf(projected).parameters())
            for (double v : j.thetaG) QCOMPARE(v, 5.0);
    }
    void liveChangesKeepTheState_data() {
        QTest::addColumn<int>("kind");
        QTest::newRow("fsmc") << static_cast<int>(sa::ControllerKind::Fsmc);
        QTest::newRow("sta") << static_cast<int>(sa::ControllerKind::Sta);
    }
    void liveChangesKeepTheState() {
        // A change the law does not read (a reaching-law bound for sta; the fuzzy model's
        // footprint, which rebuilds the nominal model and hands it over, for fsmc) must
        // leave the run exactly as it was.
        QFETCH(int, kind);
        const auto k = static_cast<sa::ControllerKind>(kind);
        const sa::Scenario s = paperCase(k, 2.0);
        const auto straight = run(s);
        sa::Simulation sim(s);
        for (int i = 0; i < 1000; ++i) sim.step();
        const sa::Vec2 before = sim.controller().stateNorm();
        QVERIFY(before.norm() > 0.0);
        sa::Scenario next = s;
        if (k == sa::ControllerKind::Fsmc)
            next.fuzzy.footprint = 0.5;  // a new nominal model; fsmc reads none
        else
            next.control.reaching.a0 = 7.0;  // sta reads no reaching law
        sim.setScenario(next);
        QCOMPARE(sim.controller().stateNorm()(0), before(0));
        QCOMPARE(sim.controller().stateNorm()(1), before(1));
        sim.runToEnd();
        QVERIFY(sameSamples(sim.recorder().samples(), straight));
        // A gain the law reads acts at once, and still keeps the state.
        sa::Simulation sim2(s);
        for (int i = 0; i < 1000; ++i) sim2.step();
        sa::Scenario gains = s;
        gains.control.linear.lambda = 6.0;
        gains.arm.m2 = 1.3;  // for sta, a new nominal model too
        sim2.setScenario(gains);
        QCOMPARE(sim2.controller().stateNorm()(0), before(0));
        QCOMPARE(sim2.controller().stateNorm()(1), before(1));
        // The initial θ_g waits for reset (needsReset), the rest takes effect now.
        if (k == sa::ControllerKind::Fsmc) {
            sa::Scenario g0 = gains;
            g0.control.fsmc.g0 = 2.0;
            sim2.setScenario(g0);
            QCOMPARE(sim2.controller().stateNorm()(0), before(0));
            sim2.reset();
            SA_COMPARE_NEAR(sim2.controller().stateNorm()(0), 5.0 * 2.0, 1e-12);
        }
    }
    void csvStateColumnsCarryTheNorm() {
        sa::Simulation sim(paperCase(sa::ControllerKind::Sta, 0.5));
        sim.runToEnd();
        const auto& v = sim.recorder().samples();
        QCOMPARE(v.front().stateNorm[0], 0.0);  // v(0) = 0: the state compute() saw
        QVERIFY(v.back().stateNorm[0] > 0.0);
        const auto& sta = dynamic_cast<const sa::Sta&>(sim.controller());
        QVERIFY(std::abs(sta.integral()(1)) > 0.0);
        sa::Simulation smc(paperCase(sa::ControllerKind::Smc, 0.5));
        smc.runToEnd();
        for (const sa::Sample& x : smc.recorder().samples())
            QVERIFY(x.stateNorm[0] == 0.0 && x.stateNorm[1] == 0.0);
    }
};

QTEST_APPLESS_MAIN(TestFsmc)
#include "test_fsmc.moc"
