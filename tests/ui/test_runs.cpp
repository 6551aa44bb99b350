// Several runs in the window, through its model: the Runs table's figures are the core's
// metrics, the charts overlay each run's own history, removing a run releases its history,
// and a run added late catches up from t = 0.
#include <QAbstractButton>
#include <QChartView>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QGraphicsTextItem>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QPushButton>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <cstring>

#include "WindowTest.h"
#include "export/RunCsv.h"
#include "io/TrajectoryCsv.h"
#include "plot/ChartPanel.h"
#include "plot/Decimate.h"
#include "plot/FigureImage.h"
#include "runs/RunList.h"
#include "runs/RunNames.h"
#include "runs/RunsPanel.h"
#include "runs/RunsTable.h"
#include "runs/Timeline.h"
#include "settings/ControlPanel.h"
#include "sim/Simulation.h"
#include "views/ArmView.h"
#include "window/MainWindow.h"

using namespace sa;
using sa::ui::MainWindow;

namespace {

Scenario quickScenario() {
    Scenario s = test::quickScenario();
    s.loop.duration = 2.0;
    return s;
}

// Runs the window's set to t (as fast as it goes), paused there, every batch taken.
void runTo(MainWindow& w, double t) {
    test::runTo(w, t, 20000);
}

// The run of s alone, stepped n times.
std::array<JointMetrics, 2> alone(const Scenario& s, long n) {
    Simulation sim(s, 0);
    for (long i = 0; i < n; ++i) sim.step();
    return sim.metrics().joints();
}

}  // namespace

class TestRuns : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { test::useTestPaths(); }
    void init() { QTest::failOnWarning(QRegularExpression(".*")); }

    void threeLawsSideBySide() {
        MainWindow w(false);
        w.useScenario(quickScenario());
        w.compare({ControllerKind::Nftsmc, ControllerKind::Smc, ControllerKind::Fsmc});
        QTRY_COMPARE(w.runs().size(), std::size_t(3));
        runTo(w, 0.5);
        const auto& runs = w.runs().runs();
        QCOMPARE(runs[0].name, QString("nftsmc"));
        QCOMPARE(runs[1].name, QString("smc"));
        QCOMPARE(runs[2].name, QString("fsmc"));
        QVERIFY(runs[0].colour != runs[1].colour && runs[1].colour != runs[2].colour &&
                runs[0].colour != runs[2].colour);
        // Each run's history is its own whole run, in lockstep.
        for (const ui::RunView& r : runs) {
            QCOMPARE(r.steps, 500L);
            QCOMPARE(r.history.samples().size(), std::size_t(500));
            QCOMPARE(r.history.samples().front().t, 0.0);
        }

        // The table's figures are the core's metrics of the same run alone.
        const ui::RunsTable& table = w.runsPanel().table();
        QCOMPARE(table.rowCount(), 3);
        for (int row = 0; row < 3; ++row) {
            const ui::RunView& r = runs[std::size_t(row)];
            const auto m = alone(r.applied, r.steps);
            QCOMPARE(*table.value(row, ui::RunsTable::Rms1), m[0].rmsError);
            QCOMPARE(*table.value(row, ui::RunsTable::Rms2), m[1].rmsError);
            QCOMPARE(*table.value(row, ui::RunsTable::Chatter1), m[0].chattering);
            QCOMPARE(*table.value(row, ui::RunsTable::MaxTau2), m[1].maxTorque);
            QCOMPARE(*table.value(row, ui::RunsTable::Energy1), m[0].torqueEnergy);
            QVERIFY(!table.value(row, ui::RunsTable::Late1));  // before the settle window
        }
        // Its CSV holds the same numbers at full precision, and names with commas quoted.
        const QList<QByteArray> lines = table.csv().trimmed().split('\n');
        QCOMPARE(lines.size(), 4);
        QVERIFY(lines[0].startsWith("run,t,rmsError1,rmsError2,"));
        const QList<QByteArray> cells = lines[2].split(',');
        QCOMPARE(cells[0], QByteArray("\"smc\""));
        QCOMPARE(cells[2].toDouble(), runs[1].metrics[0].rmsError);
        QCOMPARE(cells[4], QByteArray());  // max |e| late does not exist yet: empty
        QVERIFY(table.markdown().contains("| smc |"));

        // The charts overlay every run: its error curves are the decimation of its history,
        // the selected run's (the first) drawn last.
        w.refreshFrame();
        const ui::ChartPanel& charts = w.charts();
        QVERIFY(charts.overlays());
        QCOMPARE(w.runs().selectedId(), runs[0].id);
        const ui::Plot& errors = charts.plot(ui::ChartPanel::Errors);
        for (int k = 0; k < 3; ++k) {
            const int i = charts.overlaySeries(ui::ChartPanel::Errors, k, 1);
            QVERIFY(errors.pointCount(i) > 0);
            const ui::RunView& r = runs[std::size_t((k + 1) % 3)];
            // Every point is a sample of this run's own history (e₂ at its time).
            for (const QPointF& p : errors.points(i)) {
                const Sample* at = ui::sampleAt(r.history, p.x());
                QVERIFY(at && at->t == p.x());
                QCOMPARE(at->e[1], p.y());
            }
        }
        QCOMPARE(errors.pointCount(charts.overlaySeries(ui::ChartPanel::Errors, 3, 0)), 0);
        // The arm view draws the other two as ghosts.
        QCOMPARE(w.arm().ghosts().size(), std::size_t(2));

        // One long CSV of every run: a `run` column, then the trajectory's columns.
        QTemporaryDir dir;
        const QString csv = dir.filePath("runs.csv");
        QString error;
        QVERIFY2(ui::writeRunsCsv(w.runs(), csv, &error), qPrintable(error));
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> rows = f.readAll().trimmed().split('\n');
        QCOMPARE(rows.size(), 1 + 3 * 500);
        QCOMPARE(rows[0], QByteArray("run,") + io::trajectoryCsvHeader());
        std::string expected = "smc,";
        io::appendCsvRow(expected, runs[1].history.samples()[7]);
        QCOMPARE(rows[1 + 500 + 7] + '\n', QByteArray::fromStdString(expected));
        // The charts' export draws the overlay as the window shows it.
        QVERIFY2(ui::writeWidgetImage(w.charts(), dir.filePath("charts.png"), &error),
                 qPrintable(error));

        // Hidden, a run leaves the charts; solo, only it stays.
        w.setRunVisible(runs[1].id, false);
        w.refreshFrame();
        QCOMPARE(w.arm().ghosts().size(), std::size_t(1));
        w.soloRun(runs[2].id);
        w.refreshFrame();
        QVERIFY(!charts.overlays());
    }

    void removingARunReleasesItsHistory() {
        MainWindow w(false);
        w.useScenario(quickScenario());
        w.compare({ControllerKind::Nftsmc, ControllerKind::Smc});
        QTRY_COMPARE(w.runs().size(), std::size_t(2));
        runTo(w, 0.3);
        const int gone = w.runs().runs()[1].id;
        QCOMPARE(w.runs().samplesHeld(), std::size_t(600));
        w.removeRun(gone);
        QTRY_COMPARE(w.runs().size(), std::size_t(1));
        QVERIFY(w.runs().find(gone) == nullptr);
        QCOMPARE(w.runs().samplesHeld(), std::size_t(300));
        QCOMPARE(w.runsPanel().table().rowCount(), 1);
        // The last run stays.
        w.removeRun(w.runs().runs()[0].id);
        QTest::qWait(100);
        QCOMPARE(w.runs().size(), std::size_t(1));
    }

    void aRunAddedLateCatchesUpFromZero() {
        MainWindow w(false);
        w.useScenario(quickScenario());
        QTRY_COMPARE(w.runs().size(), std::size_t(1));
        runTo(w, 0.4);
        w.addRun(ControllerKind::Ctc);
        // Paused, it catches up to the others' time and stops there.
        QTRY_COMPARE(w.runs().size(), std::size_t(2));
        QTRY_COMPARE(w.runs().runs()[1].steps, 400L);
        QTest::qWait(100);
        const ui::RunView& late = w.runs().runs()[1];
        QCOMPARE(late.steps, 400L);
        QVERIFY(!late.lagging);
        QCOMPARE(late.history.samples().size(), std::size_t(400));
        QCOMPARE(late.history.samples().front().t, 0.0);
        QCOMPARE(late.metrics[0].rmsError, alone(late.applied, 400)[0].rmsError);
        // And then goes on in lockstep.
        runTo(w, 0.6);
        QCOMPARE(w.runs().runs()[0].steps, 600L);
        QCOMPARE(w.runs().runs()[1].steps, 600L);
    }

    void scrubbingShowsTheRecordedSampleAtT() {
        MainWindow w(false);
        w.useScenario(quickScenario());
        w.compare({ControllerKind::Nftsmc, ControllerKind::Smc});
        QTRY_COMPARE(w.runs().size(), std::size_t(2));
        runTo(w, 0.5);
        const double t = 0.2345;
        w.setCursorTime(t);
        QVERIFY(!w.worker().running());
        w.refreshFrame();
        QCOMPARE(w.cursorTime(), t);
        QCOMPARE(w.atCursor().size(), std::size_t(2));
        for (const auto& [id, shown] : w.atCursor()) {
            const ui::RunView* r = w.runs().find(id);
            // The recorded sample of step 234, the last at or before t.
            const Sample& recorded = r->history.samples()[234];
            QCOMPARE(recorded.t, 0.234);
            QVERIFY(std::memcmp(&shown, &recorded, sizeof(Sample)) == 0);
        }
        // The selected arm takes that pose; the other is a ghost in it.
        const ui::RunView& first = w.runs().runs()[0];
        QCOMPARE(w.arm().sample().q[0], first.history.samples()[234].q[0]);
        QCOMPARE(w.arm().ghosts().size(), std::size_t(1));
        QCOMPARE(w.arm().ghosts()[0].sample.q[1], w.runs().runs()[1].history.samples()[234].q[1]);
        // Every time chart draws the cursor at t, and the timeline lists the values there.
        const ui::Plot& torques = w.charts().plot(ui::ChartPanel::Torques);
        bool cursorDrawn = false;
        for (int i = 0; i < torques.seriesCount(); ++i) {
            const QList<QPointF> p = torques.points(i);
            if (p.size() == 2 && p[0].x() == t && p[1].x() == t) cursorDrawn = true;
        }
        QVERIFY(cursorDrawn);
        QVERIFY(w.timeline().values().contains("smc"));
        // Run goes back to live.
        w.setRunning(true);
        QVERIFY(std::isnan(w.cursorTime()));
        w.setRunning(false);
    }

    void aBranchStartsFromTheCursorAndKeepsTheOriginal() {
        MainWindow w(false);
        w.useScenario(quickScenario());
        QTRY_COMPARE(w.runs().size(), std::size_t(1));
        runTo(w, 0.5);
        QVERIFY(!w.branchHere());  // no cursor yet
        w.setCursorTime(0.3);
        QVERIFY(w.branchHere());
        QTRY_COMPARE(w.runs().size(), std::size_t(2));
        QTest::qWait(100);
        const ui::RunView& branch = w.runs().runs()[1];
        QCOMPARE(branch.branchedAt, 0.3);
        QVERIFY(branch.held);  // waits for its settings while paused
        QCOMPARE(branch.steps, 300L);
        QCOMPARE(branch.name, QString("nftsmc @ 0.3 s"));
        // The branch is the run the settings now edit, and the panel says so.
        QCOMPARE(w.runs().selectedId(), branch.id);
        QCOMPARE(w.controls().editedRun(), std::optional<int>(branch.id));
        auto* edited = w.controls().findChild<QLabel*>("editedRun");
        QVERIFY(edited && !edited->isHidden());
        QVERIFY2(edited->text().contains("nftsmc @ 0.3 s"), qPrintable(edited->text()));
        // Unchanged, it goes on as the original did, and charts from its start.
        runTo(w, 0.7);
        const ui::RunView& original = w.runs().runs()[0];
        const ui::RunView& b = w.runs().runs()[1];
        QCOMPARE(b.steps, 700L);
        QCOMPARE(b.history.samples().size(), std::size_t(400));
        QCOMPARE(b.history.samples().front().t, 0.3);
        QVERIFY(std::memcmp(b.history.samples().data(), original.history.samples().data() + 300,
                            400 * sizeof(Sample)) == 0);
        QCOMPARE(b.metrics[0].rmsError, original.metrics[0].rmsError);
    }

    // The window's copy of the runs: a run's history at its cap says so once; a run the
    // batch no longer lists is gone with its history; colours are reused once free.
    void runListFollowsTheBatches() {
        ui::RunList list(10);
        ui::SampleBatch b;
        b.runs.resize(2);
        b.runs[0].id = 1, b.runs[1].id = 2;
        for (int i = 0; i < 8; ++i) {
            Sample s;
            s.t = i * 1e-3;
            b.runs[0].samples.push_back(s);
        }
        QVERIFY(list.take(b));
        QVERIFY(list.newlyCapped().empty());
        QVERIFY(!list.take(b));  // 16 samples: over the cap of 10
        QCOMPARE(list.newlyCapped(), std::vector<int>{1});
        QVERIFY(list.find(1)->history.truncated());
        QVERIFY(!list.take(b));
        QVERIFY(list.newlyCapped().empty());  // once
        const QColor second = list.find(2)->colour;
        b.runs.erase(b.runs.begin());  // run 1 removed
        b.runs.push_back({});
        b.runs.back().id = 3;
        QVERIFY(list.take(b));
        QVERIFY(list.find(1) == nullptr);
        QCOMPARE(list.samplesHeld(), std::size_t(0));
        QCOMPARE(list.find(3)->colour, ui::RunList::palette()[0]);  // run 1's, free again
        QCOMPARE(list.find(2)->colour, second);
    }

    // One run diverging stops that run alone; the others go on in lockstep.
    void aDivergedRunStopsAlone() {
        MainWindow w(false);
        w.useScenario(quickScenario());
        QTRY_COMPARE(w.runs().size(), std::size_t(1));
        Scenario bad = quickScenario();
        bad.initial.q1 = 0.3;
        bad.loop.divergeLimit = 0.1;  // |q₁| = 0.3 after the first step: "diverged"
        w.worker().addRun(bad, "bad");
        QTRY_COMPARE(w.runs().size(), std::size_t(2));
        runTo(w, 0.3);
        QVERIFY(w.runs().runs()[1].status == RunStatus::Diverged);
        QCOMPARE(w.runs().runs()[1].steps, 1L);
        QCOMPARE(w.runs().runs()[0].steps, 300L);
        QVERIFY(w.runs().runs()[0].status == RunStatus::Running);
    }

    // At presentation size on a small screen the Runs tab is narrow: its buttons wrap onto
    // more rows instead of holding the whole tab group (settings beside it) 600 px wide,
    // and every button stays whole, inside the panel, clear of the others and the table.
    void theButtonsWrapWhenNarrow() {
        ui::RunList runs;
        ui::RunsPanel panel(runs);
        QFont big = panel.font();
        big.setPointSizeF(big.pointSizeF() * 1.5);
        panel.setFont(big);
        const QList<QAbstractButton*> buttons =
            panel.findChildren<QAbstractButton*>(Qt::FindDirectChildrenOnly);
        QCOMPARE(buttons.size(), 5);
        int widest = 0;
        for (QAbstractButton* b : buttons) widest = std::max(widest, b->sizeHint().width());
        QVERIFY2(panel.minimumSizeHint().width() <= widest + 10,
                 qPrintable(QString("minimum %1 px, widest button %2 px")
                                .arg(panel.minimumSizeHint().width())
                                .arg(widest)));
        panel.resize(widest + 10, 400);
        QTest::ignoreMessage(QtWarningMsg, "This plugin does not support propagateSizeHints()");
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        const QRect table = panel.findChild<QTableView*>()->geometry();
        for (QAbstractButton* b : buttons) {
            const QRect r = b->geometry();
            QVERIFY2(panel.rect().contains(r) && r.width() >= b->sizeHint().width(),
                     qPrintable(b->text()));
            QVERIFY2(!r.intersects(table), qPrintable(b->text()));
            for (QAbstractButton* other : buttons)
                QVERIFY2(other == b || !r.intersects(other->geometry()), qPrintable(b->text()));
        }
    }

    // The selected run is drawn last, over the others, so that no other run hides it.
    void theSelectedRunIsDrawnOnTop() {
        MainWindow w(false);
        w.useScenario(quickScenario());
        w.compare({ControllerKind::Nftsmc, ControllerKind::Smc, ControllerKind::Fsmc});
        QTRY_COMPARE(w.runs().size(), std::size_t(3));
        runTo(w, 0.2);
        // The legend lists the runs in the order they are drawn: its row, or its lines
        // where the names wrap.
        const auto legendText = [&w] {
            auto* view =
                qobject_cast<QChartView*>(w.charts().plot(ui::ChartPanel::Positions).widget());
            QStringList row;
            for (QLegendMarker* m : view->chart()->legend()->markers())
                if (m->isVisible()) row << m->label();
            for (QGraphicsItem* item : view->chart()->childItems())
                if (auto* t = dynamic_cast<QGraphicsTextItem*>(item);
                    t && t->isVisible() && t->objectName() == "wrappedLegend")
                    row << t->toPlainText().replace(QChar(0x00A0), ' ').replace(QChar(0x2011), '-');
            return row.join(' ');
        };
        for (const int k : {0, 1}) {
            w.selectRun(w.runs().runs()[std::size_t(k)].id);
            w.refreshFrame();
            const QString legend = legendText();
            QVERIFY2(legend.endsWith(w.runs().runs()[std::size_t(k)].name), qPrintable(legend));
        }
    }

    void namesDropWhatEveryRunShares() {
        using ui::distinctNames;
        using V = std::vector<std::string>;
        QCOMPARE(distinctNames({"smc, q₁(0) = 1.2 rad, switching = sign",
                                "nftsmc, q₁(0) = 1.2 rad, switching = sign"}),
                 (V{"smc", "nftsmc"}));
        QCOMPARE(distinctNames({"nftsmc-t2, Δ = −30 %", "nftsmc-t2", "smc, Δ = −30 %"}),
                 (V{"nftsmc-t2, Δ = −30 %", "nftsmc-t2", "smc, Δ = −30 %"}));
        QCOMPARE(distinctNames({"smc, φ = 0.1 rad"}), V{"smc, φ = 0.1 rad"});  // one: whole
        // The controller's name stays, shared or not.
        QCOMPARE(distinctNames({"smc, A = 2", "smc, A = 2, φ = 0.1 rad"}),
                 (V{"smc", "smc, φ = 0.1 rad"}));
    }

    void selectingARunEditsIt() {
        MainWindow w(false);
        w.useScenario(quickScenario());
        w.compare({ControllerKind::Nftsmc, ControllerKind::Smc});
        QTRY_COMPARE(w.runs().size(), std::size_t(2));
        QTest::qWait(50);
        const int smc = w.runs().runs()[1].id;
        w.selectRun(smc);
        QCOMPARE(w.runs().selectedId(), smc);
        QVERIFY(w.controls().scenario().control.controller.kind == ControllerKind::Smc);
        auto* lambda = w.controls().findChild<QDoubleSpinBox*>("linear.lambda");
        QVERIFY(lambda);
        lambda->setValue(2.0 * lambda->value());
        const double posted = w.controls().scenario().control.linear.lambda;
        QCOMPARE(posted, 2.0 * quickScenario().control.linear.lambda);
        QTRY_COMPARE(w.runs().find(smc)->applied.control.linear.lambda, posted);
        // The other run keeps its own settings.
        QCOMPARE(w.runs().runs()[0].applied.control.linear.lambda,
                 quickScenario().control.linear.lambda);
    }
};

QTEST_MAIN(TestRuns)
#include "test_runs.moc"
