// The window's tuner: the same search as `slidingarm tune`, in the background, cancel, and
// Apply as a new run.
#include <QAction>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTest>

#include "WindowTest.h"
#include "plot/Plot.h"
#include "sim/ScenarioDifference.h"
#include "tools/TunePanel.h"
#include "tune/ScenarioSet.h"
#include "tune/Tuner.h"
#include "window/MainWindow.h"

using namespace sa;
using sa::ui::TunePanel;

namespace {

Scenario smcRun() {
    Scenario s;
    s.plant.kind = PlantKind::Analytic;
    s.control.controller.kind = ControllerKind::Smc;
    return s;
}

// A small search: n evaluations of 0.5 s runs.
void small(TunePanel& p, int n) {
    p.findChild<QSpinBox*>("tuneEvaluations")->setValue(n);
    p.findChild<QDoubleSpinBox*>("tuneDuration")->setValue(0.5);
}

}  // namespace

class TestTunePanel : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { test::useTestPaths(); }

    // The training set is shown in the parameter tables' words, symbols and units beside
    // the field that holds it in the option's syntax, and follows its edits.
    void theTrainingSetIsSaidInWords() {
        TunePanel p;
        p.setRun(smcRun(), "smc");
        const auto* words = p.findChild<QLabel*>("tuneTrainingWords");
        QVERIFY(words);
        QCOMPARE(words->text(), QString("6 scenarios: Δ parameter error [%] = −10, 0, 10, then "
                                        "A scale = 0.5, 1, 2"));
        p.findChild<QLineEdit*>("tuneTraining")
            ->setText("uncertainty.percent=-20,20;initial.q1=-0.3,0.6");
        QCOMPARE(words->text(), QString("4 scenarios: Δ parameter error [%] = −20, 20 × "
                                        "q₁(0) link 1 angle [rad] = −0.3, 0.6"));
        p.findChild<QLineEdit*>("tuneTraining")->setText("uncertainty.percent=");
        QCOMPARE(words->text(), QString());  // no set: nothing said, the error says why
    }

    void aBadFieldIsNamedAndNothingStarts() {
        TunePanel p;
        p.setRun(smcRun(), "smc");
        p.findChild<QLineEdit*>("tuneBudget")->setText("speed<=3");
        QString error;
        QVERIFY(!p.start(&error));
        QVERIFY2(error.startsWith("Budget: ") && error.contains("speed"), qPrintable(error));
        QVERIFY(!p.running());
        p.findChild<QLineEdit*>("tuneBudget")->setText("maxTorque<=60");
        p.findChild<QLineEdit*>("tuneTraining")->setText("uncertainty.percent=-10,500");
        QVERIFY(!p.start(&error));
        QVERIFY2(error.startsWith("Training set") && error.contains("percent"), qPrintable(error));
        QVERIFY(!p.running());
    }

    // The panel's result is the tuner's own, called here directly with the same settings.
    void theSearchIsTheTunersOwn() {
        TunePanel p;
        p.setRun(smcRun(), "smc");
        small(p, 12);
        p.findChild<QLineEdit*>("tuneBudget")->setText("maxTorque<=60");
        QSignalSpy done(&p, &TunePanel::finished);
        QVERIFY(p.start());
        QVERIFY(done.wait(60000));
        QCOMPARE(p.evaluationsDone(), std::size_t(12));
        QVERIFY(p.tuned());
        // Every evaluation drawn; within the budgets the best only falls.
        QCOMPARE(p.convergence().pointCount(0) + p.convergence().pointCount(1), qsizetype(12));
        const QList<QPointF> within = p.convergence().points(0);
        QVERIFY(!within.isEmpty());
        for (qsizetype i = 1; i < within.size(); ++i)
            QVERIFY2(within[i].y() <= within[i - 1].y(),
                     qPrintable(QString("evaluation %1: %2 after %3")
                                    .arg(within[i].x())
                                    .arg(within[i].y())
                                    .arg(within[i - 1].y())));

        Scenario base = smcRun();
        base.loop.duration = 0.5;
        std::string error;
        std::vector<Scenario> training;
        const auto points = parseScenarioSet(kDefaultTrainingSet, &error);
        QVERIFY(points);
        for (const SetPoint& pt : *points) training.push_back(pt.applied(base));
        TuneSettings st;
        st.budgets = {{BudgetMetric::MaxTorque, 60.0}};
        st.evaluations = 12;
        const TuneResult r = tune(ControllerKind::Smc, training, st);
        Scenario expected = smcRun();
        applyGains(expected, r.box, r.best->gains);
        QVERIFY(*p.tuned() == expected);
        QCOMPARE(p.tuned()->loop.duration, smcRun().loop.duration);  // the run's own, not 0.5
    }

    void cancelKeepsTheBestSoFar() {
        TunePanel p;
        p.setRun(smcRun(), "smc");
        small(p, 5000);
        QSignalSpy done(&p, &TunePanel::finished);
        QVERIFY(p.start());
        QTRY_VERIFY_WITH_TIMEOUT(p.evaluationsDone() >= 3, 60000);
        p.findChild<QPushButton*>("tuneCancel")->click();
        QVERIFY(done.wait(60000));
        QVERIFY(!p.running());
        QVERIFY(p.evaluationsDone() < 5000);
        QVERIFY(p.tuned());
        QVERIFY2(p.status().startsWith("Cancelled"), qPrintable(p.status()));
    }

    void applyAddsTheTunedRunBesideTheOld() {
        ui::MainWindow w(false);
        w.useScenario(smcRun());
        QTRY_COMPARE(w.runs().size(), std::size_t(1));
        w.findChild<QAction*>("tune")->trigger();
        TunePanel* p = w.tuner();
        QVERIFY(p);
        small(*p, 6);
        QSignalSpy done(p, &TunePanel::finished);
        p->findChild<QPushButton*>("tuneStart")->click();
        QVERIFY(done.wait(60000));
        p->findChild<QPushButton*>("tuneApply")->click();
        QTRY_COMPARE(w.runs().size(), std::size_t(2));
        QTRY_VERIFY(w.runs().runs()[1].applied == *p->tuned());
        // Named, as every run is, by what differs: the tuned gains.
        QCOMPARE(w.runs().runs()[1].name, QString::fromStdString(describeDifference(
                                              w.base(), *p->tuned(), Wording::Symbols)));
        // Rounded for a reader: four significant digits, not the tuner's sixteen (leading
        // zeros are no significant digits: 0.04289 has four).
        const QString name = w.runs().runs()[1].name;
        QRegularExpressionMatchIterator numbers =
            QRegularExpression("\\d+(\\.\\d+)?").globalMatch(name);
        QVERIFY(numbers.hasNext());
        while (numbers.hasNext()) {
            QString digits = numbers.next().captured(0).remove('.');
            while (digits.startsWith('0')) digits.remove(0, 1);
            QVERIFY2(digits.size() <= 4, qPrintable(name));
        }
    }
};

QTEST_MAIN(TestTunePanel)
#include "test_tune_panel.moc"
