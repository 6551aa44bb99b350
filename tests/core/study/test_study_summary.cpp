// A study's summary from rows made by hand: the seeds' spread, the sets' figures, the
// places from the paired tests (worked out from the exact signed-rank distribution), the
// fronts, and the verdict's words for them.
#include <QTest>

#include <cmath>

#include "study/StudySummary.h"
#include "study/StudyVerdict.h"

namespace {

using sa::ControllerKind;

constexpr std::size_t kValidation = 4, kStress = 2;

/// A search and its scenario rows: validation objective base[i] + shift[i] on scenario i.
void addSearch(sa::StudyRecords& r, sa::SearchKind kind, ControllerKind law, std::uint64_t seed,
               double limit, double objective, const std::vector<double>& validation,
               double chattering, bool held = true) {
    sa::SearchRecord s;
    s.task = r.searches.size();
    s.kind = kind;
    s.law = law;
    s.seed = seed;
    s.chatteringLimit = limit;
    s.objective = objective;
    s.budgetMet = true;
    s.evaluations = 100 + seed;
    s.cap = 240;
    s.gains = {1.0};
    r.searches.push_back(s);
    for (std::size_t i = 0; i < validation.size(); ++i) {
        sa::ScenarioRecord row;
        row.task = s.task;
        row.set = sa::StudySet::Validation;
        row.scenario = i;
        row.objective = validation[i];
        row.steadyRms = {validation[i], validation[i]};
        row.rms = {2 * validation[i], 2 * validation[i]};
        row.settling = {1.0, 2.0};
        row.chattering = chattering;
        row.maxTorque = 20.0 + static_cast<double>(i);
        row.budgetHeld = held || i > 0;
        r.scenarios.push_back(row);
    }
    if (kind == sa::SearchKind::Front) return;
    for (std::size_t i = 0; i < kStress; ++i) {
        sa::ScenarioRecord row;
        row.task = s.task;
        row.set = sa::StudySet::Stress;
        row.scenario = i;
        row.objective = validation[i] * 3;
        row.steadyRms = {row.objective, row.objective};
        row.rms = row.steadyRms;
        row.settling = {1.0, 1.0};
        row.chattering = chattering;
        row.maxTorque = 30.0;
        row.budgetHeld = false;
        r.scenarios.push_back(row);
    }
}

/// smc lowest, ctc the same but for noise, sta higher everywhere: over 2 seeds × 4
/// scenarios = 8 pairs.
sa::StudyRecords rows() {
    sa::StudyRecords r;
    const std::vector<double> base{0.010, 0.020, 0.030, 0.040};
    const std::vector<double> noise{0.0011, -0.0013, 0.0017, -0.0019};
    for (std::uint64_t seed : {1, 2}) {
        const double s = seed == 1 ? 0.0 : 0.0001;
        std::vector<double> smc, ctc, sta;
        for (std::size_t i = 0; i < kValidation; ++i) {
            smc.push_back(base[i] + s);
            ctc.push_back(base[i] + s + (seed == 1 ? noise[i] : -noise[i] * 1.1));
            sta.push_back(base[i] + s + 0.01 + 0.001 * static_cast<double>(i) +
                          0.0003 * static_cast<double>(seed));
        }
        addSearch(r, sa::SearchKind::Seed, ControllerKind::Smc, seed, 30, 0.02 + 0.002 * s, smc,
                  25);
        addSearch(r, sa::SearchKind::Seed, ControllerKind::Ctc, seed, 30, seed == 1 ? 0.020 : 0.030,
                  ctc, 20, seed == 1);
        addSearch(r, sa::SearchKind::Seed, ControllerKind::Sta, seed, 30, 0.05, sta, 60);
    }
    // smc's front: at 10 N·m/s worse tracking, at 60 no better than at 30 (dominated).
    addSearch(r, sa::SearchKind::Front, ControllerKind::Smc, 1, 10, 0.03, {0.03, 0.03, 0.03, 0.03},
              9);
    addSearch(r, sa::SearchKind::Front, ControllerKind::Smc, 1, 60, 0.03, {0.03, 0.03, 0.03, 0.03},
              50);
    return r;
}

const std::vector<ControllerKind> kLaws{ControllerKind::Smc, ControllerKind::Ctc,
                                        ControllerKind::Sta};

}  // namespace

class TestStudySummary : public QObject {
    Q_OBJECT
  private slots:
    void seedsSpread() {
        const sa::StudySummary s = sa::summarizeStudy(rows(), kLaws, 0.05);
        const sa::LawSummary& ctc = s.laws[1];
        QCOMPARE(ctc.searches, std::size_t{2});
        QCOMPARE(ctc.meanObjective, 0.025);
        QVERIFY(std::abs(ctc.sdObjective - std::sqrt(2 * 0.005 * 0.005)) < 1e-15);
        QCOMPARE(ctc.bestObjective, 0.020);
        QCOMPARE(ctc.worstObjective, 0.030);
        QCOMPARE(ctc.evaluationsMin, std::size_t{101});
        QCOMPARE(ctc.evaluationsMax, std::size_t{102});
        QCOMPARE(ctc.bestTask, std::size_t{1});  // seed 1's search: the lower objective
    }
    void setFigures() {
        const sa::StudySummary s = sa::summarizeStudy(rows(), kLaws, 0.05);
        const sa::SetSummary& v = s.laws[0].validation;
        QCOMPARE(v.runs, std::size_t{8});
        QCOMPARE(v.held, std::size_t{8});
        QVERIFY(std::abs(v.meanObjective - (0.025 + 0.00005)) < 1e-15);
        QVERIFY(std::abs(v.meanRms - 2 * (0.025 + 0.00005)) < 1e-15);
        QCOMPARE(v.meanSettling, 2.0);
        QCOMPARE(v.maxTorque, 23.0);
        QCOMPARE(s.laws[1].validation.held, std::size_t{7});  // seed 2 broke it once
        QCOMPARE(s.laws[0].stress.runs, std::size_t{4});
        QCOMPARE(s.laws[0].stress.held, std::size_t{0});
    }
    // sta is above smc and ctc on all 8 pairs: exact p = 2/2⁸, Holm's factor 3 for the
    // smallest → 0.0234 < 0.05; smc and ctc differ by sign-alternating noise: not separated.
    void placesFromThePairedTests() {
        const sa::StudySummary s = sa::summarizeStudy(rows(), kLaws, 0.05);
        QCOMPARE(s.laws[0].place, std::size_t{1});
        QCOMPARE(s.laws[1].place, std::size_t{1});
        QCOMPARE(s.laws[2].place, std::size_t{3});
        const sa::PairComparison& smcSta = s.validationRanking.pairs[1];
        QCOMPARE(smcSta.b, std::size_t{2});
        QVERIFY(std::abs(smcSta.pValue - 2.0 / 256.0) < 1e-15);
        QVERIFY(smcSta.significant && smcSta.aLower);
        QVERIFY(!s.validationRanking.pairs[0].significant);
    }
    void fronts() {
        const sa::StudySummary s = sa::summarizeStudy(rows(), kLaws, 0.05);
        std::vector<const sa::FrontPoint*> smc;
        for (const sa::FrontPoint& p : s.fronts)
            if (p.law == ControllerKind::Smc) smc.push_back(&p);
        QCOMPARE(smc.size(), std::size_t{3});
        QCOMPARE(smc[0]->limit, 10.0);
        QCOMPARE(smc[1]->limit, 30.0);
        QCOMPARE(smc[1]->chattering, 25.0);
        QVERIFY(smc[0]->onFront && smc[1]->onFront && !smc[2]->onFront);
        // ctc's one point (chattering 20) beats smc's at 25 in chattering, not in tracking.
        for (const sa::FrontPoint& p : s.fronts)
            if (p.law == ControllerKind::Sta) QVERIFY(!p.onCommonFront);
    }
    void verdictNamesTheTie() {
        const sa::StudySummary s = sa::summarizeStudy(rows(), kLaws, 0.05);
        sa::StudySettings st;
        st.controllers = kLaws;
        st.seeds = 2;
        st.validationCount = kValidation;
        st.stressCount = kStress;
        st.budgetText = "chattering<=30";
        const std::vector<std::string> v = sa::studyVerdict(s, st);
        QVERIFY(v[0].find("ctc and smc, which no paired test separates") != std::string::npos);
        QVERIFY(v[0].find("1. ctc, smc; 3. sta") != std::string::npos);  // by median
        QVERIFY(v[1].find("held on every validation run for smc and sta; it held on fewer "
                          "for ctc 7 of 8") != std::string::npos);
    }
    void refusesALawWithoutSeeds() {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 (void)sa::summarizeStudy(rows(), {ControllerKind::Tsmc}, 0.05));
    }
};

QTEST_MAIN(TestStudySummary)
#include "test_study_summary.moc"
