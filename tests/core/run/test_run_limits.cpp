// A run stopped at a limit on its efforts: it stops at the first step that proves the
// limit broken, its figures are the whole run's up to that step, and its lower bounds
// are never above the whole run's values.
#include <QTest>

#include <algorithm>
#include <vector>

#include "run/Runner.h"

namespace {

// The paper's case on the analytic plant for 1 s: smc, whose torque peaks early.
sa::Scenario paperCase() {
    sa::Scenario s;
    s.plant.kind = sa::PlantKind::Analytic;
    s.loop.duration = 1.0;
    s.control.controller.kind = sa::ControllerKind::Smc;
    return s;
}

double effortOf(const sa::JointMetrics& m, int metric) {
    return metric == 0 ? m.chattering : metric == 1 ? m.maxTorque : m.torqueEnergy;
}

double boundOf(const sa::EffortBounds& b, int metric) {
    return metric == 0 ? b.chattering : metric == 1 ? b.maxTorque : b.torqueEnergy;
}

std::vector<sa::Sample> samplesOf(const sa::Scenario& s, const sa::RunLimits& limits,
                                  sa::RunResult& r) {
    std::vector<sa::Sample> out;
    r = sa::simulate(
        s, [&](const sa::Sample& x) { out.push_back(x); }, sa::StopToken::none(), limits);
    return out;
}

}  // namespace

class TestRunLimits : public QObject {
    Q_OBJECT
  private slots:
    void aBrokenLimitStopsTheRunWithTheFiguresSoFar_data() {
        QTest::addColumn<int>("metric");
        QTest::newRow("chattering") << 0;
        QTest::newRow("maxTorque") << 1;
        QTest::newRow("torqueEnergy") << 2;
    }
    void aBrokenLimitStopsTheRunWithTheFiguresSoFar() {
        QFETCH(int, metric);
        const sa::Scenario s = paperCase();
        sa::RunResult whole;
        const std::vector<sa::Sample> all = samplesOf(s, sa::RunLimits::none(), whole);
        QVERIFY(whole.status == sa::RunStatus::Finished);
        QVERIFY(!whole.overLimit);
        // Half of joint 1's whole-run value: broken somewhere inside the run.
        const double limit = 0.5 * effortOf(whole.joints[0], metric);
        sa::RunLimits limits;
        (metric == 0   ? limits.chattering
         : metric == 1 ? limits.maxTorque
                       : limits.torqueEnergy) = limit;
        sa::RunResult cut;
        const std::vector<sa::Sample> some = samplesOf(s, limits, cut);
        QVERIFY(cut.overLimit);
        QVERIFY(cut.status == sa::RunStatus::Running);
        QCOMPARE(cut.interruptedBy, 0);
        QVERIFY(cut.steps > 0 && cut.steps < whole.steps);
        QCOMPARE(static_cast<long>(some.size()), cut.steps);
        QCOMPARE(cut.time, cut.overLimit->time);
        QCOMPARE(std::string(cut.overLimit->metric), std::string(metric == 0   ? "chattering"
                                                                 : metric == 1 ? "maxTorque"
                                                                               : "torqueEnergy"));
        QCOMPARE(cut.overLimit->limit, limit);
        QVERIFY2(cut.message.rfind("stopped at t = ", 0) == 0, cut.message.c_str());
        // The samples are the whole run's first ones, bit for bit.
        for (std::size_t i = 0; i < some.size(); ++i) {
            QCOMPARE(some[i].t, all[i].t);
            QCOMPARE(some[i].tauApplied[0], all[i].tauApplied[0]);
            QCOMPARE(some[i].e[1], all[i].e[1]);
        }
        // The broken figure's bound is above the limit and never above the whole run's
        // value; so is every other bound, on both joints.
        const int j = cut.overLimit->joint;
        QVERIFY(cut.overLimit->lowerBound > limit);
        QCOMPARE(cut.overLimit->lowerBound, boundOf(cut.overLimit->bounds[j], metric));
        for (int k = 0; k < 2; ++k)
            for (int m = 0; m < 3; ++m)
                QVERIFY(boundOf(cut.overLimit->bounds[k], m) <= effortOf(whole.joints[k], m));
        // The step before did not prove it: the run stopped at the first step it could
        // (smc's torque peaks at t = 0, so max |τ| breaks at the first step).
        sa::Scenario shorter = s;
        if (cut.steps > 1) {
            shorter.loop.duration = static_cast<double>(cut.steps - 1) / s.loop.rate;
            const sa::RunResult before = sa::simulate(shorter);
            QCOMPARE(before.steps, cut.steps - 1);
            const double wholeDuration = static_cast<double>(whole.steps) / s.loop.rate;
            const double soFar = metric == 0
                                     ? before.joints[j].chattering * before.time / wholeDuration
                                     : effortOf(before.joints[j], metric);
            QVERIFY(soFar <= limit * (1 + 1e-12));
        }
        // The figures are those of the run cut at that step.
        shorter.loop.duration = static_cast<double>(cut.steps) / s.loop.rate;
        const sa::RunResult prefix = sa::simulate(shorter);
        QCOMPARE(prefix.steps, cut.steps);
        for (int k = 0; k < 2; ++k) {
            QCOMPARE(cut.joints[k].rmsError, prefix.joints[k].rmsError);
            QCOMPARE(cut.joints[k].maxTorque, prefix.joints[k].maxTorque);
            QCOMPARE(cut.joints[k].torqueEnergy, prefix.joints[k].torqueEnergy);
            QCOMPARE(cut.joints[k].chattering, prefix.joints[k].chattering);
            QCOMPARE(cut.joints[k].iae, prefix.joints[k].iae);
        }
    }

    void limitsNotReachedLeaveTheRunAsItWas() {
        const sa::Scenario s = paperCase();
        const sa::RunResult whole = sa::simulate(s);
        sa::RunLimits limits;
        limits.chattering = std::max(whole.joints[0].chattering, whole.joints[1].chattering);
        limits.maxTorque = std::max(whole.joints[0].maxTorque, whole.joints[1].maxTorque);
        limits.torqueEnergy = std::max(whole.joints[0].torqueEnergy, whole.joints[1].torqueEnergy);
        const sa::RunResult r = sa::simulate(s, {}, sa::StopToken::none(), limits);
        QVERIFY(!r.overLimit);
        QVERIFY(r.status == sa::RunStatus::Finished);
        QCOMPARE(r.steps, whole.steps);
        QCOMPARE(r.message, whole.message);
        for (int k = 0; k < 2; ++k) {
            QCOMPARE(r.joints[k].rmsError, whole.joints[k].rmsError);
            QCOMPARE(r.joints[k].chattering, whole.joints[k].chattering);
            QCOMPARE(r.joints[k].maxTorque, whole.joints[k].maxTorque);
            QCOMPARE(r.joints[k].torqueEnergy, whole.joints[k].torqueEnergy);
        }
    }

    void aDivergenceIsReportedAsOne() {
        // With (almost) no torque the arm falls and leaves a divergence limit of 2 within
        // the first seconds; no effort limit can break.
        sa::Scenario s = paperCase();
        s.loop.duration = 5.0;
        s.loop.torqueLimit = 1e-9;
        s.loop.divergeLimit = 2.0;
        sa::RunLimits limits;
        limits.maxTorque = 1.0;
        limits.chattering = 1.0;
        const sa::RunResult r = sa::simulate(s, {}, sa::StopToken::none(), limits);
        QVERIFY(r.status == sa::RunStatus::Diverged);
        QVERIFY(!r.overLimit);
        QVERIFY2(r.message.rfind("diverged at t = ", 0) == 0, r.message.c_str());
    }
};

QTEST_APPLESS_MAIN(TestRunLimits)
#include "test_run_limits.moc"
