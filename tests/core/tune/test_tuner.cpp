// The tuner against problems with known answers, and its promises: every returned
// point meets the budget and the rules, and a seed reproduces a run.
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "Tolerance.h"
#include "run/Runner.h"
#include "tune/Tuner.h"

namespace {

// Computed torque on the exact nominal plant: no uncertainty, no disturbance, the
// analytic plant, 2 s. q̇(0) = q̇d(0), so e(0) = (0.2, −0.2) and ė(0) = 0.
sa::Scenario ctcNominal() {
    sa::Scenario s;
    s.plant.kind = sa::PlantKind::Analytic;
    s.uncertainty.percent = 0.0;
    s.disturbance.amplitude = 0.0;
    s.initial = {.q1 = 0.2, .q2 = 0.8, .dq1 = 1.0, .dq2 = 0.0};
    s.loop.duration = 2.0;
    s.control.controller.kind = sa::ControllerKind::Ctc;
    return s;
}

struct Figures {
    double rms = 0.0, maxTorque = 0.0;
};

Figures ctcFigures(double kp, double kd) {
    sa::Scenario s = ctcNominal();
    s.control.ctc.kp = kp;
    s.control.ctc.kd = kd;
    const sa::RunResult r = sa::simulate(s);
    return {0.5 * (r.joints[0].rmsError + r.joints[1].rmsError),
            std::max(r.joints[0].maxTorque, r.joints[1].maxTorque)};
}

// The kp at which max |τ| reaches T for this kd, by bisection (max |τ| grows with kp:
// the torque at t = 0 is M0 (q̈d − kp e(0)) + C0 q̇ + G0).
double kpOnTheBudget(double kd, double T, double lo, double hi) {
    for (int i = 0; i < 60; ++i) {
        const double mid = std::sqrt(lo * hi);
        (ctcFigures(mid, kd).maxTorque > T ? hi : lo) = mid;
    }
    return lo;  // the feasible side
}

// Two 0.5 s runs of the paper's case on the analytic plant: ±10 % uncertainty.
std::vector<sa::Scenario> shortRuns(sa::ControllerKind k) {
    sa::Scenario s;
    s.plant.kind = sa::PlantKind::Analytic;
    s.loop.duration = 0.5;
    s.control.controller.kind = k;
    std::vector<sa::Scenario> out{s, s};
    out[0].uncertainty.percent = -10.0;
    out[1].uncertainty.percent = 10.0;
    return out;
}

}  // namespace

class TestTuner : public QObject {
    Q_OBJECT
  private slots:
    void computedTorqueOnTheBudget() {
        const double T = 40.0;
        const auto box = sa::searchBox(sa::ControllerKind::Ctc);
        QCOMPARE(box[0].field.path, std::string("ctc.kp"));
        // The reference answer: on the constraint max |τ| = T the best kd, by a scan of
        // kd (log spaced) and a golden-section refinement, kp by bisection for each kd.
        QVERIFY(ctcFigures(box[0].hi, 14.4).maxTorque > T);
        QVERIFY(ctcFigures(box[0].lo, 14.4).maxTorque < T);
        const auto rmsAt = [&](double kd) {
            kd = std::clamp(kd, box[1].lo, box[1].hi);
            return ctcFigures(kpOnTheBudget(kd, T, box[0].lo, box[0].hi), kd).rms;
        };
        double bestKd = box[1].lo, bestRms = INFINITY;
        const int scan = 40;
        for (int i = 0; i <= scan; ++i) {
            const double kd = box[1].at(double(i) / scan);
            const double r = rmsAt(kd);
            if (r < bestRms) bestRms = r, bestKd = kd;
        }
        const double step = std::pow(box[1].hi / box[1].lo, 1.0 / scan);
        double a = std::log(std::max(bestKd / step, box[1].lo)),
               b = std::log(std::min(bestKd * step, box[1].hi));
        const double g = (std::sqrt(5.0) - 1.0) / 2.0;
        double c = b - g * (b - a), d = a + g * (b - a);
        double fc = rmsAt(std::exp(c)), fd = rmsAt(std::exp(d));
        for (int i = 0; i < 40; ++i) {
            if (fc < fd) {
                b = d, d = c, fd = fc;
                c = b - g * (b - a), fc = rmsAt(std::exp(c));
            } else {
                a = c, c = d, fc = fd;
                d = a + g * (b - a), fd = rmsAt(std::exp(d));
            }
        }
        const double kdRef = std::exp(0.5 * (a + b));
        const double kpRef = kpOnTheBudget(kdRef, T, box[0].lo, box[0].hi);
        const double rmsRef = ctcFigures(kpRef, kdRef).rms;

        sa::TuneSettings settings;
        settings.budgets = {{sa::BudgetMetric::MaxTorque, T}};
        settings.evaluations = 300;
        settings.jobs = 1;
        const sa::Scenario s = ctcNominal();
        const sa::TuneResult r = sa::tune(sa::ControllerKind::Ctc, {&s, 1}, settings);
        QVERIFY(r.best);
        QVERIFY(r.budgetMet(settings.budgets));
        const double kp = r.best->gains[0], kd = r.best->gains[1];
        std::printf(
            "reference: kp %.6g kd %.6g rms %.8g; tuned (%zu evaluations): kp %.6g kd "
            "%.6g rms %.8g max|tau| %.6g\n",
            kpRef, kdRef, rmsRef, r.evaluations.size(), kp, kd, r.best->objective,
            r.best->budgetValues[0]);
        // The tuner's point, rerun independently, has the figures it reported.
        const Figures again = ctcFigures(kp, kd);
        QCOMPARE(again.rms, r.best->objective);
        QCOMPARE(again.maxTorque, r.best->budgetValues[0]);
        QVERIFY(again.maxTorque <= T);
        // It lies on the constraint and matches the reference optimum.
        SA_COMPARE_NEAR(again.maxTorque, T, 1e-3 * T);
        SA_COMPARE_NEAR(r.best->objective, rmsRef, 1e-4 * rmsRef);
        SA_COMPARE_NEAR(kp, kpRef, 2e-3 * kpRef);
        SA_COMPARE_NEAR(kd, kdRef, 2e-2 * kdRef);
    }

    void refusedPointsAreNotRun() {
        // α ≤ β breaks eq. (9)'s rule: refused by the tables, no figure at all.
        const sa::Scenario s = shortRuns(sa::ControllerKind::Nftsmc)[0];
        const auto box = sa::searchBox(sa::ControllerKind::Nftsmc);
        std::vector<double> gains;
        for (const sa::TunedGain& g : box) gains.push_back(g.field.get(s));
        gains[5] = 1.2;  // alpha
        gains[6] = 1.5;  // beta
        sa::TuneSettings settings;
        const auto e = sa::evaluatePoint({&s, 1}, box, gains, settings);
        QVERIFY(e);
        QVERIFY(e->status == sa::PointStatus::Refused);
        QVERIFY2(e->note.find("nftsmc.alpha") != std::string::npos, e->note.c_str());
        QCOMPARE(e->figures.runs, std::size_t{0});
        QVERIFY(e->budgetValues.empty());
    }

    void everyReturnedPointMeetsTheBudgetAndTheRules_data() {
        QTest::addColumn<int>("kind");
        for (const sa::ControllerEntry& e : sa::controllers())
            QTest::newRow(std::string(e.name).c_str()) << static_cast<int>(e.kind);
    }
    void everyReturnedPointMeetsTheBudgetAndTheRules() {
        QFETCH(int, kind);
        const auto k = static_cast<sa::ControllerKind>(kind);
        const std::vector<sa::Scenario> training = shortRuns(k);
        sa::TuneSettings settings;
        settings.budgets = {{sa::BudgetMetric::MaxTorque, 60.0},
                            {sa::BudgetMetric::Chattering, 40.0}};
        settings.evaluations = 60;
        const sa::TuneResult r = sa::tune(k, training, settings);
        QCOMPARE(r.evaluations.size(), std::size_t{60});
        QVERIFY(r.best);
        QVERIFY(r.budgetMet(settings.budgets));
        std::size_t refused = 0;
        for (const sa::PointEvaluation& e : r.evaluations) {
            QVERIFY(!sa::better(e, *r.best, settings.budgets));
            if (e.status == sa::PointStatus::Refused) {
                ++refused;
                QCOMPARE(e.figures.runs, std::size_t{0});
            }
        }
        // The best point, rerun on its own: valid by every rule, within the budget, and
        // the figures the tuner reported.
        double sum = 0.0;
        for (sa::Scenario s : training) {
            sa::applyGains(s, r.box, r.best->gains);
            sa::validate(s);
            const sa::RunResult run = sa::simulate(s);
            QVERIFY(run.status == sa::RunStatus::Finished);
            for (const sa::JointMetrics& m : run.joints) {
                QVERIFY(m.maxTorque <= 60.0);
                QVERIFY(m.chattering <= 40.0);
            }
            sum += sa::scenarioObjective(settings.objective, run);
        }
        QCOMPARE(sum / double(training.size()), r.best->objective);
        std::printf("%s: %zu of 60 points refused by a rule; best rms %.5g\n",
                    std::string(sa::toString(k)).c_str(), refused, r.best->objective);
    }

    void aSeedReproducesTheRun() {
        const std::vector<sa::Scenario> training = shortRuns(sa::ControllerKind::Nftsmc);
        sa::TuneSettings settings;
        settings.budgets = {{sa::BudgetMetric::MaxTorque, 60.0}};
        settings.evaluations = 40;
        settings.seed = 7;
        settings.jobs = 1;
        const sa::TuneResult a = sa::tune(sa::ControllerKind::Nftsmc, training, settings);
        settings.jobs = 2;  // the threads run one point's scenarios: the same search
        const sa::TuneResult b = sa::tune(sa::ControllerKind::Nftsmc, training, settings);
        settings.seed = 8;
        const sa::TuneResult c = sa::tune(sa::ControllerKind::Nftsmc, training, settings);
        QCOMPARE(a.evaluations.size(), b.evaluations.size());
        bool differs = false;
        for (std::size_t i = 0; i < a.evaluations.size(); ++i) {
            QVERIFY(a.evaluations[i].gains == b.evaluations[i].gains);
            QCOMPARE(a.evaluations[i].objective, b.evaluations[i].objective);
            QVERIFY(a.evaluations[i].budgetValues == b.evaluations[i].budgetValues);
            if (i < c.evaluations.size() && c.evaluations[i].gains != a.evaluations[i].gains)
                differs = true;
        }
        QVERIFY(differs);  // another seed, another search
        // The first point is the scenario's own gains.
        const auto box = sa::searchBox(sa::ControllerKind::Nftsmc);
        for (std::size_t i = 0; i < box.size(); ++i)
            QCOMPARE(a.evaluations[0].gains[i], box[i].field.get(training[0]));
    }

    // The caller's stop ends the search before the next point, with what was evaluated
    // kept: the same first points as an unstopped search of the same seed.
    void aStopKeepsWhatWasEvaluated() {
        const std::vector<sa::Scenario> training = shortRuns(sa::ControllerKind::Smc);
        sa::TuneSettings settings;
        settings.evaluations = 30;
        settings.seed = 3;
        settings.jobs = 1;
        const sa::TuneResult whole = sa::tune(sa::ControllerKind::Smc, training, settings);
        std::size_t seen = 0;
        const sa::TuneResult cut = sa::tune(
            sa::ControllerKind::Smc, training, settings,
            [&](const sa::PointEvaluation&, const sa::PointEvaluation&) { ++seen; },
            [&] { return seen >= 5; });
        QVERIFY(cut.stopped && !whole.stopped);
        QCOMPARE(cut.interruptedBy, 0);
        QCOMPARE(cut.evaluations.size(), std::size_t(5));
        QVERIFY(cut.best.has_value());
        for (std::size_t i = 0; i < 5; ++i)
            QVERIFY(cut.evaluations[i].gains == whole.evaluations[i].gains);
    }

    void anUnmetBudgetGivesTheClosestPoint() {
        const std::vector<sa::Scenario> training = shortRuns(sa::ControllerKind::Smc);
        sa::TuneSettings settings;
        settings.budgets = {{sa::BudgetMetric::MaxTorque, 1e-3}};  // gravity alone needs more
        settings.evaluations = 30;
        const sa::TuneResult r = sa::tune(sa::ControllerKind::Smc, training, settings);
        QVERIFY(r.best);
        QVERIFY(!r.budgetMet(settings.budgets));
        for (const sa::PointEvaluation& e : r.evaluations)
            if (e.status == sa::PointStatus::Ran)
                QVERIFY(e.violation(settings.budgets) >= r.best->violation(settings.budgets));
    }
};

QTEST_APPLESS_MAIN(TestTuner)
#include "test_tuner.moc"
