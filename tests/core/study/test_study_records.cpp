// The study's rows as CSV: read back to the same bits (what makes a merged study equal
// to the whole one), and refused with the line and the cell when they are damaged.
#include <QTest>

#include <cmath>
#include <cstring>
#include <limits>

#include "study/StudyRecords.h"

namespace {

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

std::vector<sa::SearchRecord> searches() {
    sa::SearchRecord a;
    a.task = 0;
    a.kind = sa::SearchKind::Seed;
    a.law = sa::ControllerKind::Smc;
    a.seed = 18446744073709551615ULL;
    a.chatteringLimit = 30;
    a.objective = 1.0 / 3.0;
    a.budgetMet = true;
    a.evaluations = 117;
    a.cap = 240;
    a.converged = true;
    a.overBudget = 40;
    a.refused = 2;
    a.diverged = 1;
    a.gains = {0.1, 2.5e-300, 4.9e-324, -0.0, 1e300};
    sa::SearchRecord b;
    b.task = 1;
    b.kind = sa::SearchKind::Front;
    b.law = sa::ControllerKind::NftsmcT2;
    b.objective = std::numeric_limits<double>::quiet_NaN();
    b.chatteringLimit = 7.5;
    return {a, b};
}

}  // namespace

class TestStudyRecords : public QObject {
    Q_OBJECT
  private slots:
    void searchesReadBackToTheSameBits() {
        const auto rows = searches();
        std::string error;
        const auto back = sa::parseSearchesCsv(sa::searchesCsv(rows), &error);
        QVERIFY2(back, error.c_str());
        QCOMPARE(back->size(), std::size_t{2});
        const sa::SearchRecord& a = (*back)[0];
        QCOMPARE(a.seed, rows[0].seed);
        QVERIFY(sameBits(a.objective, rows[0].objective));
        QCOMPARE(a.gains.size(), rows[0].gains.size());
        for (std::size_t i = 0; i < a.gains.size(); ++i)
            QVERIFY(sameBits(a.gains[i], rows[0].gains[i]));
        QVERIFY(a.law == sa::ControllerKind::Smc);
        QVERIFY(a.budgetMet && a.converged);
        QCOMPARE(a.overBudget, std::size_t{40});
        QVERIFY((*back)[1].kind == sa::SearchKind::Front);
        QVERIFY(std::isnan((*back)[1].objective));
        QVERIFY((*back)[1].gains.empty());
        // Written again, the text is the same.
        QCOMPARE(sa::searchesCsv(*back), sa::searchesCsv(rows));
    }
    void scenariosReadBackToTheSameBits() {
        sa::ScenarioRecord r;
        r.task = 3;
        r.set = sa::StudySet::Stress;
        r.scenario = 5;
        r.objective = 0.1 + 0.2;
        r.steadyRms = {1e-5, std::numeric_limits<double>::quiet_NaN()};
        r.rms = {0.02, 0.03};
        r.settling = {1.25, std::numeric_limits<double>::quiet_NaN()};
        r.chattering = 29.999999999999996;
        r.maxTorque = 25;
        r.budgetHeld = true;
        std::string error;
        const auto back = sa::parseScenariosCsv(sa::scenariosCsv({r}), &error);
        QVERIFY2(back, error.c_str());
        const sa::ScenarioRecord& b = back->front();
        QVERIFY(b.set == sa::StudySet::Stress);
        QVERIFY(sameBits(b.objective, r.objective));
        QVERIFY(sameBits(b.chattering, r.chattering));
        QVERIFY(std::isnan(b.steadyRms[1]) && std::isnan(b.settling[1]));
        QVERIFY(b.budgetHeld && !b.diverged);
    }
    void damagedRowsAreRefusedWithTheirLine() {
        std::string text = sa::searchesCsv(searches());
        std::string error;
        std::string bad = text;
        bad.replace(bad.find(",smc,"), 5, ",smx,");
        QVERIFY(!sa::parseSearchesCsv(bad, &error));
        QCOMPARE(error, std::string("line 2: 'smx' is no controller"));
        bad = text;
        bad.replace(bad.find("117"), 3, "1x7");
        QVERIFY(!sa::parseSearchesCsv(bad, &error));
        QCOMPARE(error, std::string("line 2: '1x7' is no whole number"));
        QVERIFY(!sa::parseSearchesCsv(text.substr(0, text.size() - 3), &error));
        QVERIFY(error.rfind("line 3:", 0) == 0);
        QVERIFY(!sa::parseSearchesCsv("task,kind\n", &error));
        QVERIFY(error.rfind("line 1: the header", 0) == 0);
        QVERIFY(!sa::parseScenariosCsv("", &error));
    }
};

QTEST_MAIN(TestStudyRecords)
#include "test_study_records.moc"
