// "All controllers" over runs that have a history: the window asks first (a dialog named
// "replaceRuns"), Cancel by default. Cancel keeps every run, the branch included; Replace
// puts one run per law from t = 0; Add beside keeps the runs and adds the laws not run yet,
// as many as there is room for.
#include <QAbstractButton>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QTest>
#include <algorithm>
#include <vector>

#include "WindowTest.h"
#include "run/RunSet.h"
#include "runs/RunList.h"
#include "runs/RunsPanel.h"
#include "window/MainWindow.h"

using namespace sa;
using sa::ui::MainWindow;

namespace {

std::vector<int> ids(const MainWindow& w) {
    std::vector<int> out;
    for (const ui::RunView& r : w.runs().runs()) out.push_back(r.id);
    return out;
}

// Three laws run to 0.5 s and a branch of the first at 0.3 s: four runs with a history.
void fourRunsAndABranch(MainWindow& w) {
    Scenario s = test::quickScenario();
    s.loop.duration = 2.0;
    w.useScenario(s);
    QTRY_COMPARE(w.runs().size(), std::size_t(1));
    w.compare({ControllerKind::Nftsmc, ControllerKind::Smc, ControllerKind::Ctc});
    QTRY_COMPARE(w.runs().size(), std::size_t(3));
    test::runTo(w, 0.5, 20000);
    w.setCursorTime(0.3);
    QVERIFY(w.branchHere());
    QTRY_COMPARE(w.runs().size(), std::size_t(4));
    QTest::qWait(100);
}

// Clicks All controllers; the dialog it opens, asked of 4 runs.
QMessageBox* ask(MainWindow& w) {
    auto* all = w.runsPanel().findChild<QAbstractButton*>("allControllers");
    if (!all) return nullptr;
    // The offscreen platform says so for any top-level window (the dialog).
    QTest::ignoreMessage(QtWarningMsg, "This plugin does not support propagateSizeHints()");
    all->click();
    for (QMessageBox* box : w.findChildren<QMessageBox*>("replaceRuns"))
        if (box->isVisible()) return box;  // not the one answered before, closing
    return nullptr;
}

}  // namespace

class TestAllControllers : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { test::useTestPaths(); }
    void init() { QTest::failOnWarning(QRegularExpression(".*")); }

    void cancelKeepsEveryRun() {
        MainWindow w(false);
        fourRunsAndABranch(w);
        const std::vector<int> before = ids(w);
        QMessageBox* box = ask(w);
        QVERIFY(box);
        QVERIFY(box->defaultButton() == box->button(QMessageBox::Cancel));
        QVERIFY(box->button(QMessageBox::Ok) && box->button(QMessageBox::Ok)->text() == "Replace");
        QVERIFY(box->findChild<QPushButton*>("addBeside"));
        QVERIFY2(box->text().contains("4 runs"), qPrintable(box->text()));
        box->button(QMessageBox::Cancel)->click();
        QTest::qWait(200);
        QCOMPARE(ids(w), before);
        QVERIFY(w.runs().runs()[3].branchedAt >= 0.0);
        w.setRunning(false);
    }

    void replacePutsOneRunPerLaw() {
        MainWindow w(false);
        fourRunsAndABranch(w);
        QMessageBox* box = ask(w);
        QVERIFY(box);
        box->button(QMessageBox::Ok)->click();
        QTRY_COMPARE(w.runs().size(), allControllers().size());
        for (const ui::RunView& r : w.runs().runs()) QCOMPARE(r.branchedAt, -1.0);
        w.setRunning(false);
    }

    // Four runs of three laws: room for four more, of the five laws not run yet.
    void addBesideKeepsTheRuns() {
        MainWindow w(false);
        fourRunsAndABranch(w);
        const std::vector<int> before = ids(w);
        QMessageBox* box = ask(w);
        QVERIFY(box);
        auto* add = box->findChild<QPushButton*>("addBeside");
        QVERIFY(add && add->isEnabled());
        QVERIFY2(box->informativeText().contains("adds 4 of the 5 laws"),
                 qPrintable(box->informativeText()));
        add->click();
        QTRY_COMPARE(w.runs().size(), RunSet::kMaxRuns);
        QTest::qWait(100);
        std::vector<int> now = ids(w);
        now.resize(before.size());
        QCOMPARE(now, before);
        QVERIFY(w.runs().runs()[3].branchedAt >= 0.0);
        // Each law added once, none of the three already run.
        std::vector<ControllerKind> laws;
        for (const ui::RunView& r : w.runs().runs())
            if (r.branchedAt < 0.0) laws.push_back(r.applied.control.controller.kind);
        std::sort(laws.begin(), laws.end());
        QVERIFY(std::adjacent_find(laws.begin(), laws.end()) == laws.end());
        QCOMPARE(laws.size(), std::size_t(7));
        // The set is full now: All controllers waits for a run to be removed.
        auto* all = w.runsPanel().findChild<QAbstractButton*>("allControllers");
        QVERIFY(all && !all->isEnabled());
        w.setRunning(false);
    }
};

QTEST_MAIN(TestAllControllers)
#include "test_all_controllers.moc"
