// The Runs table at 1280 × 720 with a run whose name is long (a tuned run's changed gains):
// the Run column's header stays in view, the metrics are not pushed out of it, and the
// names stay in place (a frozen column) while the metrics scroll sideways.
#include <QDockWidget>
#include <QHeaderView>
#include <QRegularExpression>
#include <QScrollBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

#include "OffscreenScreen.h"
#include "WindowTest.h"
#include "runs/RunList.h"
#include "runs/RunsPanel.h"
#include "runs/RunsTable.h"
#include "window/MainWindow.h"

using namespace sa;
using sa::ui::MainWindow;
using sa::ui::RunsTable;

namespace {

// Where column c of `view` lies, in the table's viewport, and whether all of it shows.
bool wholeInView(const QTableView& view, int c) {
    const int x = view.columnViewportPosition(c);
    return x >= 0 && x + view.columnWidth(c) <= view.viewport()->width();
}

}  // namespace

class TestRunsTable : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { test::useTestPaths(); }
    void init() { QTest::failOnWarning(QRegularExpression(".*")); }

    void longNamesKeepTheMetricsInView() {
        MainWindow w(false);
        QTest::ignoreMessage(QtWarningMsg, "This plugin does not support propagateSizeHints()");
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        Scenario first = test::quickScenario();
        first.control.controller.kind = ControllerKind::NftsmcT2;  // a name with a hyphen
        w.useScenario(first);
        QTRY_COMPARE(w.runs().size(), std::size_t(1));
        // A tuner's applied run: six gains changed to many digits.
        Scenario tuned = first;
        tuned.control.reaching.k01 = 5.471624869265729;
        tuned.control.reaching.k02 = 0.6283185307179586;
        tuned.control.reaching.a0 = 2.718281828459045;
        tuned.control.reaching.a1 = 0.5772156649015329;
        tuned.control.reaching.a2 = 0.1414213562373095;
        tuned.control.controller.boundaryLayer = 0.005471624869265729;
        w.addScenarioRun(tuned, "tuned");
        QTRY_COMPARE(w.runs().size(), std::size_t(2));
        QTest::qWait(100);
        QVERIFY2(w.runs().runs()[1].name.size() > 60, qPrintable(w.runs().runs()[1].name));
        auto* dock = w.findChild<QDockWidget*>("runsDock");
        QVERIFY(dock);
        dock->raise();
        QCoreApplication::processEvents();
        QTableView& table = w.runsPanel().view();
        QTRY_VERIFY(table.isVisible() && table.viewport()->width() > 100);
        QCoreApplication::processEvents();
        const auto header = [&] {
            return QString("%1 px wide: Run %2 px at %3, RMS e₁ at %4")
                .arg(table.viewport()->width())
                .arg(table.columnWidth(RunsTable::Name))
                .arg(table.columnViewportPosition(RunsTable::Name))
                .arg(table.columnViewportPosition(RunsTable::Rms1));
        };
        // The name's column takes at most a third of the table: the figures that follow
        // it (Shown, t, both RMS) show whole without scrolling.
        QVERIFY2(table.columnWidth(RunsTable::Name) <= table.viewport()->width() / 3 + 1,
                 qPrintable(header()));
        QVERIFY2(wholeInView(table, RunsTable::Name), qPrintable(header()));
        QVERIFY2(wholeInView(table, RunsTable::Rms1), qPrintable(header()));
        // A short name shows whole, on one line (it broke at its hyphen: "nfts…" over "t2").
        const QString shortName = w.runs().runs()[0].name;
        QVERIFY2(table.columnWidth(RunsTable::Name) >=
                     table.fontMetrics().horizontalAdvance(shortName) + 14,
                 qPrintable(shortName + ": " + header()));
        QVERIFY(!table.wordWrap());
        // The names stay in place while the table scrolls sideways.
        auto* frozen = table.findChild<QTableView*>("frozenColumn");
        QVERIFY(frozen && frozen->isVisible());
        QCOMPARE(frozen->model(), table.model());
        QVERIFY(frozen->selectionModel() == table.selectionModel());
        table.horizontalScrollBar()->setValue(table.horizontalScrollBar()->maximum());
        QCoreApplication::processEvents();
        QVERIFY(table.horizontalScrollBar()->maximum() > 0);
        QCOMPARE(frozen->columnWidth(RunsTable::Name), table.columnWidth(RunsTable::Name));
        QCOMPARE(frozen->x(), table.frameWidth());
        QVERIFY(!frozen->isColumnHidden(RunsTable::Name));
        for (int c = RunsTable::Shown; c < RunsTable::ColumnCount; ++c)
            QVERIFY(frozen->isColumnHidden(c));
        QCOMPARE(frozen->horizontalHeader()->height(), table.horizontalHeader()->height());
        // The whole name in its tooltip.
        const QModelIndex tip = frozen->model()->index(1, RunsTable::Name);
        QVERIFY(tip.data(Qt::ToolTipRole).toString().startsWith(w.runs().runs()[1].name));
        w.setRunning(false);
    }
};

int main(int argc, char** argv) {
    std::vector<char*> args;
    const QByteArray spec = sa::test::screenArgument(argc, argv, "1280x720", args);
    QTemporaryDir dir;
    if (!sa::test::useOffscreenScreen(spec, dir)) return 2;
    int n = int(args.size());
    QApplication app(n, args.data());
    TestRunsTable t;
    return QTest::qExec(&t, n, args.data());
}

#include "test_runs_table.moc"
