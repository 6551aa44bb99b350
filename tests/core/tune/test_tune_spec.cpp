// The tuner's inputs: budgets, scenario sets and the search boxes drawn from the tables.
#include <QTest>

#include <cmath>

#include "Tolerance.h"
#include "control/ControllerRegistry.h"
#include "tune/ScenarioSet.h"
#include "tune/SearchBox.h"
#include "tune/TuneSpec.h"

class TestTuneSpec : public QObject {
    Q_OBJECT
  private slots:
    void budgetsParse() {
        std::string error;
        const auto b = sa::parseBudgets(" chattering <= 20 ,maxTorque<=1.5e1", &error);
        QVERIFY2(b.has_value(), error.c_str());
        QCOMPARE(b->size(), std::size_t{2});
        QVERIFY((*b)[0].metric == sa::BudgetMetric::Chattering);
        QCOMPARE((*b)[0].limit, 20.0);
        QVERIFY((*b)[1].metric == sa::BudgetMetric::MaxTorque);
        QCOMPARE((*b)[1].limit, 15.0);
    }

    // A budget limits the metric table's figures of effort, read by the table's accessor.
    void budgetMetricsAreTheTablesEffortFigures() {
        sa::JointMetrics m;
        m.chattering = 7;
        m.maxTorque = 8;
        m.torqueEnergy = 9;
        for (const std::string_view name : sa::budgetMetricNames()) {
            const sa::MetricInfo* info = sa::findMetric(name);
            QVERIFY2(info && info->effort, std::string(name).c_str());
            sa::BudgetMetric b{};
            QVERIFY(sa::parseBudgetMetric(name, b));
            QVERIFY(std::optional(sa::budgetValueOf(b, m)) == info->get(m));
        }
        QCOMPARE(sa::budgetValueOf(sa::BudgetMetric::MaxTorque, m), 8.0);
    }

    void badBudgetsNameThePart_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("part");
        QTest::newRow("unknown metric") << "chatter<=3"
                                        << "unknown metric 'chatter'";
        QTest::newRow("no operator") << "maxTorque=3"
                                     << "must read metric<=limit";
        QTest::newRow("zero limit") << "maxTorque<=0"
                                    << "greater than 0";
        QTest::newRow("not a number") << "maxTorque<=3x"
                                      << "greater than 0";
        QTest::newRow("infinite") << "maxTorque<=inf"
                                  << "greater than 0";
        QTest::newRow("twice") << "maxTorque<=3,maxTorque<=4"
                               << "limited twice";
        QTest::newRow("empty") << ""
                               << "no budget";
        QTest::newRow("empty part") << "maxTorque<=3,"
                                    << "must read";
        QTest::newRow("at least") << "maxTorque>=3"
                                  << "must read metric<=limit";
        QTest::newRow("not an effort") << "rms<=3"
                                       << "unknown metric 'rms'; one of chattering, maxTorque, "
                                          "torqueEnergy";
    }
    void badBudgetsNameThePart() {
        QFETCH(QString, text);
        QFETCH(QString, part);
        std::string error;
        QVERIFY(!sa::parseBudgets(text.toStdString(), &error));
        QVERIFY2(QString::fromStdString(error).contains(part), error.c_str());
    }

    void setsExpand() {
        std::string error;
        const auto train = sa::parseScenarioSet(sa::kDefaultTrainingSet, &error);
        QVERIFY2(train.has_value(), error.c_str());
        QCOMPARE(train->size(), std::size_t{6});
        sa::Scenario base;
        base.uncertainty.percent = 10;
        base.disturbance.amplitude = 1;
        const double u[] = {-10, 0, 10, 10, 10, 10}, a[] = {1, 1, 1, 0.5, 1, 2};
        for (std::size_t i = 0; i < 6; ++i) {
            const sa::Scenario s = (*train)[i].applied(base);
            QCOMPARE(s.uncertainty.percent, u[i]);
            QCOMPARE(s.disturbance.amplitude, a[i]);
        }
        const auto product = sa::parseScenarioSet("initial.q1=1,2;initial.q2=0.3,0.4,0.5", &error);
        QVERIFY(product.has_value());
        QCOMPARE(product->size(), std::size_t{6});
        QCOMPARE((*product)[1].applied(base).initial.q1, 1.0);  // the last factor fastest
        QCOMPARE((*product)[1].applied(base).initial.q2, 0.4);
        QCOMPARE((*product)[3].applied(base).initial.q1, 2.0);
        QCOMPARE((*product)[1].label(), std::string("initial.q1=1 initial.q2=0.4"));
        const auto validation = sa::parseScenarioSet(sa::kDefaultValidationSet, &error);
        QVERIFY2(validation.has_value(), error.c_str());
        QCOMPARE(validation->size(), std::size_t{6});
    }

    void badSetsNameThePart_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("part");
        QTest::newRow("unknown field") << "initial.q9=1"
                                       << "unknown field 'initial.q9'";
        QTest::newRow("choice") << "plant.kind=1"
                                << "'plant.kind' is not a numeric field";
        QTest::newRow("flag") << "plant.bulletRK4=1"
                              << "is not a numeric field";
        QTest::newRow("bad value") << "initial.q1=1,x"
                                   << "'x' is not a number";
        QTest::newRow("empty value") << "initial.q1=1,,2"
                                     << "'' is not a number";
        QTest::newRow("fraction of a whole number")
            << "plant.substeps=2,2.5"
            << "plant.substeps = 2.5: must be a whole number";
        QTest::newRow("outside the range") << "uncertainty.percent=0,-100"
                                           << "uncertainty.percent = -100: must lie in";
        QTest::newRow("not finite") << "initial.q1=inf"
                                    << "initial.q1 = inf: must be a finite number";
        QTest::newRow("a field twice in a group") << "initial.q1=0;initial.q2=1;initial.q1=1"
                                                  << "names initial.q1 twice";
        QTest::newRow("no equals") << "initial.q1"
                                   << "must read FIELD=V";
        QTest::newRow("empty group") << "initial.q1=1+"
                                     << "an empty group";
        QTest::newRow("too many") << "initial.q1=" + QString("1,").repeated(10000) + "1"
                                  << "more than 10000";
    }
    void badSetsNameThePart() {
        QFETCH(QString, text);
        QFETCH(QString, part);
        std::string error;
        QVERIFY(!sa::parseScenarioSet(text.toStdString(), &error));
        QVERIFY2(QString::fromStdString(error).contains(part), error.c_str());
    }

    void boxesLieInTheTables() {
        const sa::Scenario defaults;
        for (const sa::ControllerEntry& e : sa::controllers()) {
            const auto box = sa::searchBox(e.kind);
            QVERIFY2(!box.empty(), std::string(e.name).c_str());
            for (const sa::TunedGain& g : box) {
                const std::string what = std::string(e.name) + " " + g.field.path;
                // Each searched gain is one the law reads.
                const std::string section = g.field.path.substr(0, g.field.path.find('.'));
                bool read = section == "controller";
                sa::visitSections([&](auto s) {
                    if (s.name == section && e.reads(sa::controlSectionOf(s))) read = true;
                });
                QVERIFY2(read, what.c_str());
                QVERIFY2(g.field.info.range.contains(g.lo), what.c_str());
                QVERIFY2(g.field.info.range.contains(g.hi), what.c_str());
                QVERIFY2(g.lo < g.hi, what.c_str());
                const double hand = g.field.get(defaults);
                QVERIFY2(g.lo <= hand && hand <= g.hi, what.c_str());
                if (g.logarithmic) {  // three decades either side unless the range ends first
                    QVERIFY2(g.hi / g.lo > 100.0, what.c_str());
                    QVERIFY2(g.lo >= hand * (1e-3 - 1e-12), what.c_str());
                    QVERIFY2(g.hi <= hand * (1e3 + 1e-9), what.c_str());
                }
                for (double u : {0.0, 0.25, 0.5, 1.0}) {
                    const double x = g.at(u);
                    QVERIFY2(g.field.info.range.contains(x), what.c_str());
                    SA_COMPARE_NEAR(g.unitOf(x), u, 1e-12);
                }
                SA_COMPARE_NEAR(g.at(g.unitOf(hand)), hand, 1e-12 * hand);
            }
        }
        // Examples of the rule (SearchBox.h): k01 = 5 on a log scale, α over (1, 10].
        const auto nftsmc = sa::searchBox(sa::ControllerKind::Nftsmc);
        QCOMPARE(nftsmc[0].field.path, std::string("reaching.k01"));
        QVERIFY(nftsmc[0].logarithmic);
        SA_COMPARE_NEAR(nftsmc[0].lo, 5e-3, 1e-15);
        SA_COMPARE_NEAR(nftsmc[0].hi, 1000.0 * (1 - 0.0), 1e-6);  // the table's closed end
        QCOMPARE(nftsmc[5].field.path, std::string("nftsmc.alpha"));
        QVERIFY(!nftsmc[5].logarithmic);
        SA_COMPARE_NEAR(nftsmc[5].lo, 1.0, 1e-8);
        QCOMPARE(nftsmc[5].hi, 10.0);
    }
};

QTEST_APPLESS_MAIN(TestTuneSpec)
#include "test_tune_spec.moc"
