// The tuner against problems with known answers, and its promises: every returned
// point meets the budget and the rules, and a seed reproduces a run.
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "Tolerance.h"
#include "run/Runner.h"
#include "tune/Convergence.h"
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
        // Points stopped over budget give the local search no objective: fsmc, whose own
        // gains break the chattering budget, needs more than 60 evaluations to meet it.
        settings.evaluations = 120;
        const sa::TuneResult r = sa::tune(k, training, settings);
        QCOMPARE(r.evaluations.size(), std::size_t{120});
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
        std::printf("%s: %zu of 120 points refused by a rule; best rms %.5g\n",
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

    // A point whose runs break the budget is stopped at that step: its budget values are
    // lower bounds of the whole runs' (never above them, above the limit for the one
    // broken), and it ranks after any feasible point.
    void anOverBudgetPointIsStoppedWithLowerBounds() {
        const std::vector<sa::Scenario> training = shortRuns(sa::ControllerKind::Smc);
        const auto box = sa::searchBox(sa::ControllerKind::Smc);
        std::vector<double> gains;
        for (const sa::TunedGain& g : box) gains.push_back(g.field.get(training[0]));
        sa::TuneSettings full;
        full.budgets = {{sa::BudgetMetric::Chattering, 1e6}, {sa::BudgetMetric::MaxTorque, 1e6}};
        full.stopOverBudget = false;
        const auto whole = sa::evaluatePoint(training, box, gains, full);
        QVERIFY(whole && whole->status == sa::PointStatus::Ran);
        // Half the hand-tuned gains' max |τ|: broken early in each run.
        sa::TuneSettings settings = full;
        settings.budgets[1].limit = 0.5 * whole->budgetValues[1];
        full.budgets = settings.budgets;
        const auto exact = sa::evaluatePoint(training, box, gains, full);
        settings.stopOverBudget = true;
        const auto cut = sa::evaluatePoint(training, box, gains, settings);
        QVERIFY(exact && cut);
        QVERIFY(exact->status == sa::PointStatus::Ran);
        QVERIFY(cut->status == sa::PointStatus::OverBudget);
        QVERIFY2(cut->note.find("maxTorque") != std::string::npos, cut->note.c_str());
        QVERIFY(cut->measured() && !cut->feasible(settings.budgets));
        QCOMPARE(cut->budgetValues.size(), std::size_t{2});
        QVERIFY(cut->budgetValues[1] > settings.budgets[1].limit);
        for (std::size_t i = 0; i < 2; ++i) QVERIFY(cut->budgetValues[i] <= exact->budgetValues[i]);
        QVERIFY(cut->violation(settings.budgets) > 0.0);
        QVERIFY(cut->violation(settings.budgets) <= exact->violation(settings.budgets));
        // Ranked after a feasible point, before a refused one, by violation among the rest.
        sa::PointEvaluation feasible = *whole;
        feasible.index = 5;
        feasible.budgetValues = {1.0, 1.0};
        sa::PointEvaluation refused;
        refused.status = sa::PointStatus::Refused;
        QVERIFY(sa::better(feasible, *cut, settings.budgets));
        QVERIFY(!sa::better(*cut, feasible, settings.budgets));
        QVERIFY(sa::better(*cut, refused, settings.budgets));
        sa::PointEvaluation farther = *exact;
        farther.index = 1;
        farther.budgetValues[1] = 10.0 * settings.budgets[1].limit;
        QVERIFY(sa::better(*cut, farther, settings.budgets));
    }

    // A point that meets the budget runs every scenario to its end either way.
    void aFeasiblePointIsTheSameStoppedOrNot() {
        const std::vector<sa::Scenario> training = shortRuns(sa::ControllerKind::Nftsmc);
        const auto box = sa::searchBox(sa::ControllerKind::Nftsmc);
        std::vector<double> gains;
        for (const sa::TunedGain& g : box) gains.push_back(g.field.get(training[0]));
        sa::TuneSettings settings;
        settings.budgets = {{sa::BudgetMetric::MaxTorque, 500.0},
                            {sa::BudgetMetric::Chattering, 1e5},
                            {sa::BudgetMetric::TorqueEnergy, 1e6}};
        settings.stopOverBudget = true;
        const auto a = sa::evaluatePoint(training, box, gains, settings);
        settings.stopOverBudget = false;
        const auto b = sa::evaluatePoint(training, box, gains, settings);
        QVERIFY(a && b);
        QVERIFY(a->status == sa::PointStatus::Ran && a->feasible(settings.budgets));
        QVERIFY(b->status == sa::PointStatus::Ran);
        QCOMPARE(a->objective, b->objective);
        QVERIFY(a->budgetValues == b->budgetValues);
        QCOMPARE(a->figures.rms[0], b->figures.rms[0]);
        QCOMPARE(a->figures.rms[1], b->figures.rms[1]);
        QCOMPARE(a->figures.chattering, b->figures.chattering);
        QCOMPARE(a->figures.maxTorque, b->figures.maxTorque);
        QCOMPARE(a->figures.torqueEnergy, b->figures.torqueEnergy);
        QVERIFY(a->figures.maxErrorLate == b->figures.maxErrorLate);
        QCOMPARE(a->note, b->note);
    }

    // A divergence before any budget breaks is a divergence, stopped or not.
    void aDivergingPointStillDiverges() {
        std::vector<sa::Scenario> training = shortRuns(sa::ControllerKind::Ctc);
        for (sa::Scenario& s : training) {
            s.loop.duration = 5.0;
            s.loop.torqueLimit = 1e-9;  // the arm falls
            s.loop.divergeLimit = 2.0;
        }
        const auto box = sa::searchBox(sa::ControllerKind::Ctc);
        const std::vector<double> gains{box[0].field.get(training[0]),
                                        box[1].field.get(training[0])};
        sa::TuneSettings settings;
        settings.budgets = {{sa::BudgetMetric::MaxTorque, 25.0},
                            {sa::BudgetMetric::Chattering, 20.0}};
        const auto e = sa::evaluatePoint(training, box, gains, settings);
        QVERIFY(e);
        QVERIFY(e->status == sa::PointStatus::Diverged);
        QVERIFY2(e->note.rfind("diverged at t = ", 0) == 0, e->note.c_str());
        QVERIFY(!e->measured());
    }

    // With stopping on, a tuning that meets the budget returns the figures of whole runs.
    void aStoppedSearchReturnsWholeFigures() {
        const std::vector<sa::Scenario> training = shortRuns(sa::ControllerKind::Smc);
        sa::TuneSettings settings;
        settings.budgets = {{sa::BudgetMetric::MaxTorque, 60.0},
                            {sa::BudgetMetric::Chattering, 40.0}};
        settings.evaluations = 60;
        const sa::TuneResult r = sa::tune(sa::ControllerKind::Smc, training, settings);
        std::size_t stopped = 0;
        for (const sa::PointEvaluation& e : r.evaluations)
            if (e.status == sa::PointStatus::OverBudget) ++stopped;
        QVERIFY(stopped > 0);  // the budget is tight: some points break it
        QVERIFY(r.best && r.budgetMet(settings.budgets));
        settings.stopOverBudget = false;
        const auto again = sa::evaluatePoint(training, r.box, r.best->gains, settings);
        QVERIFY(again);
        QCOMPARE(again->objective, r.best->objective);
        QVERIFY(again->budgetValues == r.best->budgetValues);
    }

    // When no point meets the budget, the closest one is run again to its end.
    void anUnmetBudgetGivesTheClosestPointWhole() {
        const std::vector<sa::Scenario> training = shortRuns(sa::ControllerKind::Smc);
        sa::TuneSettings settings;
        settings.budgets = {{sa::BudgetMetric::MaxTorque, 1e-3}};
        settings.evaluations = 20;
        const sa::TuneResult r = sa::tune(sa::ControllerKind::Smc, training, settings);
        QVERIFY(r.best);
        QVERIFY(r.best->status == sa::PointStatus::Ran);
        const sa::PointEvaluation& asSeen = r.evaluations[r.best->index];
        QVERIFY(asSeen.status == sa::PointStatus::OverBudget);
        QVERIFY(asSeen.budgetValues[0] <= r.best->budgetValues[0]);
        QVERIFY(asSeen.gains == r.best->gains);
    }

    void theConvergenceRule() {
        const double nan = std::nan("");
        const std::vector<double> flat{nan, nan, 2.0, 1.0, 1.0, 1.0, 1.0};
        QVERIFY(!sa::hasConverged(flat, 0, 1e-3));  // off
        QVERIFY(sa::hasConverged(flat, 3, 1e-3));   // 1.0 over the last three
        QVERIFY(!sa::hasConverged(flat, 4, 1e-3));  // 2.0 → 1.0 within four
        QVERIFY(sa::hasConverged(flat, 4, 0.5));    // a halving is within 50 %
        QVERIFY(!sa::hasConverged(flat, 5, 10.0));  // the window reaches before a feasible point
        QVERIFY(!sa::hasConverged(flat, 7, 10.0));  // fewer evaluations than the window
        const std::vector<double> slow{1.0, 0.9995, 0.999, 0.9985};
        QVERIFY(sa::hasConverged(slow, 3, 2e-3));
        QVERIFY(!sa::hasConverged(slow, 3, 1e-3));
        const std::vector<double> none{nan, nan, nan, nan};
        QVERIFY(!sa::hasConverged(none, 2, 1.0));
    }

    // computedTorqueOnTheBudget's problem: its objective stops improving long before 3000
    // evaluations, and the window ends the search; the same window on a cap it does not
    // reach leaves converged false.
    void theWindowEndsASearchThatStopsImproving() {
        sa::TuneSettings settings;
        settings.budgets = {{sa::BudgetMetric::MaxTorque, 40.0}};
        settings.evaluations = 3000;
        settings.jobs = 1;
        settings.convergenceWindow = 50;
        settings.convergenceTolerance = 1e-6;
        const sa::Scenario s = ctcNominal();
        const sa::TuneResult r = sa::tune(sa::ControllerKind::Ctc, {&s, 1}, settings);
        QVERIFY(r.converged);
        QVERIFY(r.evaluations.size() < settings.evaluations);
        QVERIFY(r.budgetMet(settings.budgets));
        std::printf("converged after %zu of %zu evaluations, rms %.8g\n", r.evaluations.size(),
                    settings.evaluations, r.best->objective);
        // The search ended in the local phase, its best feasible objective flat over the window.
        QVERIFY(r.evaluations.back().local);
        std::vector<double> best;
        double held = std::nan("");
        std::size_t localStart = 0;
        for (const sa::PointEvaluation& e : r.evaluations) {
            if (e.feasible(settings.budgets) && !(e.objective >= held)) held = e.objective;
            best.push_back(held);
            if (!e.local) localStart = best.size();
        }
        QVERIFY(sa::hasConverged(std::span<const double>(best).subspan(localStart),
                                 settings.convergenceWindow, settings.convergenceTolerance));
        // The global phase converged before its share too, and handed over early.
        QVERIFY(localStart < 2100);
        // A window wider than the cap: the cap ends the search, not converged.
        settings.evaluations = 40;
        settings.convergenceWindow = 100;
        const sa::TuneResult capped = sa::tune(sa::ControllerKind::Ctc, {&s, 1}, settings);
        QVERIFY(!capped.converged);
        settings.convergenceWindow = 0;
        const sa::TuneResult off = sa::tune(sa::ControllerKind::Ctc, {&s, 1}, settings);
        QVERIFY(!off.converged);
        QCOMPARE(capped.evaluations.size(), off.evaluations.size());
        for (std::size_t i = 0; i < off.evaluations.size(); ++i)
            QVERIFY(capped.evaluations[i].gains == off.evaluations[i].gains);
    }
};

QTEST_APPLESS_MAIN(TestTuner)
#include "test_tuner.moc"
