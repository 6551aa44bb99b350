// The fixed-step loop: tracking by every controller, step counts, divergence,
// determinism, and how live and reset-only settings take effect.
#include <QTest>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "Tolerance.h"
#include "sim/Simulation.h"

namespace {

// The nominal case: analytic plant equal to the controller's model, no disturbance.
sa::Scenario nominal(sa::ControllerKind kind) {
    sa::Scenario s;
    s.plant.kind = sa::PlantKind::Analytic;
    s.uncertainty.percent = 0.0;
    s.disturbance.amplitude = 0.0;
    s.control.controller.kind = kind;
    return s;
}

bool sameSamples(const std::vector<sa::Sample>& a, const std::vector<sa::Sample>& b) {
    // Sample is plain doubles: bitwise equality is exact equality, NaN included.
    return a.size() == b.size() &&
           std::memcmp(a.data(), b.data(), a.size() * sizeof(sa::Sample)) == 0;
}

sa::ArmState stateOf(const sa::Sample& s) {
    return {{s.q[0], s.q[1]}, {s.dq[0], s.dq[1]}};
}

}  // namespace

class TestSimulation : public QObject {
    Q_OBJECT
  private slots:
    void everyControllerTracksTheSine() {
        for (sa::ControllerKind kind : sa::allControllers()) {
            sa::Scenario s = nominal(kind);
            s.loop.duration = 10.0;
            sa::Simulation sim(s);
            QVERIFY(sim.runToEnd() == sa::RunStatus::Finished);
            double worst = 0.0;
            for (const auto& smp : sim.recorder().samples())
                if (smp.t >= 5.0) worst = std::max({worst, std::abs(smp.e[0]), std::abs(smp.e[1])});
            const auto m = sim.metrics().joints();
            const std::string name(sa::toString(kind));
            qInfo(
                "%-10s RMS e = (%.3e, %.3e) rad, max|e|(t>=5) = %.3e rad, chattering = (%.3g, "
                "%.3g) N·m/s, ∫τ² = (%.4g, %.4g)",
                name.c_str(), m[0].rmsError, m[1].rmsError, worst, m[0].chattering, m[1].chattering,
                m[0].torqueEnergy, m[1].torqueEnergy);
            QVERIFY2(worst < 0.05,
                     (name + ": max |e| for t >= 5 s = " + std::to_string(worst)).c_str());
        }
    }

    void stepCountAndRecorderMatchDurationTimesRate() {
        sa::Scenario s = nominal(sa::ControllerKind::Ctc);
        s.loop.duration = 0.5;
        sa::Simulation sim(s);
        QCOMPARE(sim.totalSteps(), 500L);
        QVERIFY(sim.runToEnd() == sa::RunStatus::Finished);
        QCOMPARE(sim.stepCount(), 500L);
        QCOMPARE(sim.recorder().samples().size(), std::size_t{500});
        QCOMPARE(sim.metrics().samples(), 500L);
        QCOMPARE(sim.time(), 0.5);
        QCOMPARE(sim.recorder().samples()[7].t, 7 * 1e-3);
        QVERIFY(sim.finished());

        s.loop.rate = 333.0;  // 0.3 s × 333 Hz = 99.9: rounded to 100 steps
        s.loop.duration = 0.3;
        sa::Simulation odd(s);
        odd.runToEnd();
        QCOMPARE(odd.stepCount(), 100L);
        QCOMPARE(odd.recorder().samples().size(), std::size_t{100});
        QCOMPARE(odd.dt(), 1.0 / 333.0);
    }

    void recorderCapTruncatesButTheRunGoesOn() {
        sa::Scenario s = nominal(sa::ControllerKind::Ctc);
        s.loop.duration = 0.5;
        sa::Simulation sim(s, 100);
        sim.runToEnd();
        QCOMPARE(sim.stepCount(), 500L);
        QCOMPARE(sim.recorder().samples().size(), std::size_t{100});
        QVERIFY(sim.recorder().truncated());
        QCOMPARE(sim.metrics().samples(), 500L);
    }

    void sampleHoldsWhatTheControllerSaw() {
        sa::Scenario s = nominal(sa::ControllerKind::Ctc);
        s.disturbance.amplitude = 1.5;
        s.disturbance.frequency = 2.0;
        s.loop.duration = 0.2;
        sa::Simulation sim(s);
        sim.runToEnd();
        const auto& v = sim.recorder().samples();
        QCOMPARE(v[0].q[0], s.initial.q1);
        QCOMPARE(v[0].q[1], s.initial.q2);
        for (std::size_t k = 0; k < v.size(); k += 37) {
            const auto r = sa::evaluateReference(s.reference, v[k].t);
            QCOMPARE(v[k].qd[1], r.q[1]);
            QCOMPARE(v[k].e[0], v[k].q[0] - r.q[0]);
            QCOMPARE(v[k].de[1], v[k].dq[1] - r.dq[1]);
            QCOMPARE(v[k].dist[0], sa::disturbance(s.disturbance, v[k].t)[0]);
            // The torque is the controller's output for the recorded state.
            const auto out = sim.controller().compute(stateOf(v[k]), r, v[k].t);
            QCOMPARE(v[k].tau[0], out.torque[0]);
            QCOMPARE(v[k].tauEq[1], out.equivalent[1]);
        }
        // Zero-order hold: the next state is the plant's response to τ + d over dt.
        auto plant = sa::makePlant(s.plant, sa::perturbed(s.arm, s.uncertainty));
        plant->reset(stateOf(v[10]));
        plant->advance(
            sa::Vec2(v[10].tau[0], v[10].tau[1]) + sa::Vec2(v[10].dist[0], v[10].dist[1]),
            sim.dt());
        QCOMPARE(plant->state().q[0], v[11].q[0]);
        QCOMPARE(plant->state().dq[1], v[11].dq[1]);
    }

    void torqueLimitClamps() {
        sa::Scenario s = nominal(sa::ControllerKind::Ctc);
        s.loop.torqueLimit = 2.0;  // below the ≈ 3.9 N·m gravity torque of link 1 at q1 = 0.2
        s.loop.duration = 0.5;
        sa::Simulation sim(s);
        sim.runToEnd();
        double maxTau = 0.0;
        for (const auto& smp : sim.recorder().samples())
            maxTau = std::max({maxTau, std::abs(smp.tau[0]), std::abs(smp.tau[1])});
        QCOMPARE(maxTau, 2.0);
        QCOMPARE(sim.metrics().joints()[0].maxTorque, 2.0);
    }

    void stepReferenceStartsAtTheInitialPose() {
        sa::Scenario s = nominal(sa::ControllerKind::Ctc);
        s.reference.kind = sa::ReferenceKind::Step;
        s.loop.duration = 3.0;
        sa::Simulation sim(s);
        sim.runToEnd();
        const auto& first = sim.recorder().samples().front();
        QCOMPARE(first.e[0], 0.0);
        QCOMPARE(first.e[1], 0.0);
        const auto& last = sim.recorder().samples().back();
        QCOMPARE(last.qd[0], s.reference.step1);
        QVERIFY(std::abs(last.e[1]) < 1e-3);
    }

    void divergenceStopsTheRunAndKeepsTheSamples() {
        // Computed torque with k_d dt = 20 at 10 Hz: the sampled loop is unstable and the
        // error grows by about that factor per step.
        sa::Scenario s = nominal(sa::ControllerKind::Ctc);
        s.loop.rate = 10.0;
        s.control.ctc.kp = 100.0;
        s.control.ctc.kd = 200.0;
        sa::Simulation sim(s);
        QVERIFY(sim.runToEnd() == sa::RunStatus::Diverged);
        QVERIFY(sim.stepCount() < sim.totalSteps());
        QVERIFY(sim.stepCount() > 1);  // a blow-up over several steps, not a bad start
        const std::string& msg = sim.divergenceMessage();
        char head[64];
        std::snprintf(head, sizeof head, "diverged at t = %.3f s: q = (", sim.time());
        QVERIFY2(msg.rfind(head, 0) == 0, msg.c_str());
        QVERIFY2(msg.find("dq = (") != std::string::npos, msg.c_str());
        qInfo("%s", msg.c_str());
        const auto x = sim.state();
        QVERIFY(!(std::abs(x.q[0]) <= 1e3 && std::abs(x.q[1]) <= 1e3 && std::abs(x.dq[0]) <= 1e3 &&
                  std::abs(x.dq[1]) <= 1e3));
        // Every step taken is recorded, and those samples are finite.
        QCOMPARE(static_cast<long>(sim.recorder().samples().size()), sim.stepCount());
        for (const auto& smp : sim.recorder().samples()) QVERIFY(std::isfinite(smp.q[0]));
        // Afterwards step() does nothing.
        const long n = sim.stepCount();
        const double t = sim.time();
        const sa::Sample& again = sim.step();
        QCOMPARE(sim.stepCount(), n);
        QCOMPARE(sim.time(), t);
        QCOMPARE(again.t, sim.recorder().samples().back().t);
        QVERIFY(sim.status() == sa::RunStatus::Diverged);
        // reset() clears it.
        sim.reset();
        QVERIFY(sim.status() == sa::RunStatus::Running);
        QVERIFY(sim.divergenceMessage().empty());
        QCOMPARE(sim.stepCount(), 0L);
    }

    void divergeLimitIsTheThreshold() {
        // With (almost) no torque the arm falls from near the upright pose; a limit of
        // 2 (rad, rad/s) is crossed within the first seconds, and the run stops at that step.
        sa::Scenario s = nominal(sa::ControllerKind::Ctc);
        s.loop.torqueLimit = 1e-9;
        s.loop.divergeLimit = 2.0;
        sa::Simulation sim(s);
        QVERIFY(sim.runToEnd() == sa::RunStatus::Diverged);
        auto largest = [](const sa::ArmState& x) {
            return std::max(
                {std::abs(x.q[0]), std::abs(x.q[1]), std::abs(x.dq[0]), std::abs(x.dq[1])});
        };
        const auto& prev = sim.recorder().samples().back();  // the state the last step started from
        QVERIFY(largest(stateOf(prev)) <= 2.0);
        QVERIFY(largest(sim.state()) > 2.0);
        QVERIFY(sim.stepCount() > 10);
    }

    void runsAreDeterministic() {
        sa::Scenario s;  // Bullet plant, fuzzy model, uncertainty and disturbance
        s.loop.duration = 2.0;
        sa::Simulation a(s), b(s);
        a.runToEnd();
        b.runToEnd();
        QVERIFY(sameSamples(a.recorder().samples(), b.recorder().samples()));
        const auto first = a.recorder().samples();
        a.reset();
        a.runToEnd();
        QVERIFY(sameSamples(a.recorder().samples(), first));
    }

    void invalidScenarioIsRefusedAndChangesNothing() {
        sa::Scenario s = nominal(sa::ControllerKind::Nftsmc);
        s.loop.duration = 0.5;
        sa::Simulation sim(s), untouched(s);
        for (int k = 0; k < 100; ++k) {
            sim.step();
            untouched.step();
        }
        sa::Scenario bad = s;
        bad.control.nftsmc.beta = 2.3;
        bad.control.reaching.k01 = 50.0;  // a valid change in the same call must not leak in
        SA_EXPECT_FIELD_ERROR(sim.setScenario(bad), "nftsmc.beta");
        QCOMPARE(sim.scenario().control.nftsmc.beta, s.control.nftsmc.beta);
        QCOMPARE(sim.scenario().control.reaching.k01, s.control.reaching.k01);
        sim.runToEnd();
        untouched.runToEnd();
        QVERIFY(sameSamples(sim.recorder().samples(), untouched.recorder().samples()));
        // The constructor refuses too.
        SA_EXPECT_FIELD_ERROR(sa::Simulation{bad}, "nftsmc.beta");
    }

    void liveGainChangeActsAtTheNextStep() {
        sa::Scenario s = nominal(sa::ControllerKind::Ctc);
        sa::Simulation sim(s), old(s);
        for (int k = 0; k < 200; ++k) {
            sim.step();
            old.step();
        }
        sa::Scenario next = s;
        next.control.ctc.kp = 60.0;
        next.control.ctc.kd = 4.0;
        sim.setScenario(next);
        const sa::Sample smp = sim.step();
        const sa::Sample was = old.step();
        QCOMPARE(smp.q[0], was.q[0]);  // same state seen
        // Oracle: a fresh controller with the new gains, on the same model, from that state.
        auto fresh =
            sa::makeController(next.control, std::make_shared<sa::ExactNominalModel>(next.arm));
        const auto out =
            fresh->compute(stateOf(smp), sa::evaluateReference(next.reference, smp.t), smp.t);
        QCOMPARE(smp.tau[0], out.torque[0]);
        QCOMPARE(smp.tau[1], out.torque[1]);
        QVERIFY(smp.tau[0] != was.tau[0]);
    }

    void liveUncertaintyAndFuzzyRebuildWhatChanged() {
        sa::Scenario s;  // nftsmc-t2 on the fuzzy model
        s.plant.kind = sa::PlantKind::Analytic;
        sa::Simulation sim(s);
        for (int k = 0; k < 50; ++k) sim.step();
        sa::Scenario next = s;
        next.uncertainty.percent = -20.0;
        next.fuzzy.setsPerJoint = 5;
        sim.setScenario(next);
        // The model is the fuzzy one with the new settings.
        const sa::FuzzyNominalModel expected(next.arm, next.fuzzy);
        const sa::Vec2 q(0.3, -0.4);
        QCOMPARE(sim.nominalModel().gravity(q)[0], expected.gravity(q)[0]);
        QCOMPARE(sim.nominalModel().inertia(q)(0, 1), expected.inertia(q)(0, 1));
        // The plant keeps its state and takes the new parameters.
        const sa::ArmState x = sim.state();
        const sa::Sample smp = sim.step();
        QCOMPARE(smp.q[1], x.q[1]);
        auto plant = sa::makePlant(next.plant, sa::perturbed(next.arm, next.uncertainty));
        plant->reset(x);
        plant->advance(sa::Vec2(smp.tau[0], smp.tau[1]) + sa::Vec2(smp.dist[0], smp.dist[1]),
                       sim.dt());
        QCOMPARE(sim.state().q[0], plant->state().q[0]);
        QCOMPARE(sim.state().dq[1], plant->state().dq[1]);
    }

    void resetOnlySettingsWaitForReset() {
        sa::Scenario s = nominal(sa::ControllerKind::Ctc);
        sa::Simulation sim(s);
        for (int k = 0; k < 10; ++k) sim.step();
        const sa::ArmState before = sim.state();
        sa::Scenario next = s;
        next.loop.rate = 500.0;
        next.initial.q1 = -0.3;
        next.plant.kind = sa::PlantKind::Bullet;
        sim.setScenario(next);
        QCOMPARE(sim.scenario().loop.rate, 500.0);  // the pending settings
        QCOMPARE(sim.dt(), 1e-3);                   // the loop still runs the old ones
        QCOMPARE(sim.state().q[0], before.q[0]);
        QCOMPARE(sim.totalSteps(), 20000L);
        sim.step();
        QCOMPARE(sim.time(), 11e-3);
        sim.reset();
        QCOMPARE(sim.dt(), 2e-3);
        QCOMPARE(sim.totalSteps(), 10000L);
        QCOMPARE(sim.state().q[0], -0.3);
        QCOMPARE(sim.lastSample().q[0], -0.3);
        QCOMPARE(sim.stepCount(), 0L);
        QVERIFY(sim.recorder().samples().empty());
    }
};

QTEST_APPLESS_MAIN(TestSimulation)
#include "test_simulation.moc"
