// The window against its worker, offscreen. Every Qt warning fails the test.
#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QImage>
#include <QPointer>
#include <QSlider>
#include <QStandardPaths>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <limits>

#include "Tolerance.h"
#include "WindowTest.h"
#include "control/Controller.h"
#include "control/ControllerRegistry.h"
#include "export/RunCsv.h"
#include "plot/ChartPanel.h"
#include "plot/FigureImage.h"
#include "plot/PlotExport.h"
#include "settings/ControlPanel.h"
#include "sim/Reference.h"
#include "sim/Simulation.h"
#include "views/ArmView.h"
#include "views/FuzzyView.h"
#include "window/MainWindow.h"

using namespace sa;
using sa::ui::MainWindow;

namespace {

// A quick, exactly reproducible run: exact-model NFTSMC on the RK4 plant.
using test::quickScenario;

// Lets every queued batch arrive.
void settle() {
    for (int i = 0; i < 10; ++i) QTest::qWait(20);
}

// Every curve of every chart, as the last frame plotted it.
std::vector<QList<QPointF>> plotted(const ui::ChartPanel& charts) {
    std::vector<QList<QPointF>> curves;
    for (int c = 0; c < ui::ChartPanel::ChartCount; ++c) {
        const ui::Plot& p = charts.plot(ui::ChartPanel::Chart(c));
        for (int i = 0; i < p.seriesCount(); ++i) curves.push_back(p.points(i));
    }
    return curves;
}

// The latest time on the positions chart's q₁ curve; -inf when it is empty.
double newestPlotted(const ui::ChartPanel& charts) {
    double t = -std::numeric_limits<double>::infinity();
    for (const QPointF& p : charts.plot(ui::ChartPanel::Positions).points(0))
        t = std::max(t, p.x());
    return t;
}

}  // namespace

class TestWindow : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { test::useTestPaths(); }
    void init() { QTest::failOnWarning(QRegularExpression(".*")); }

    void gainSliderChangesTheRunningController() {
        MainWindow w(false);
        w.useScenario(quickScenario());
        w.setRunning(true);
        QTRY_VERIFY(w.history().samples().size() > 50);
        const ControlParams before = w.applied().control;
        auto* slider = w.controls().findChild<QSlider*>("reaching.k01/slider");
        QVERIFY(slider);
        slider->setValue(slider->value() + 200);
        const double k01 = w.controls().scenario().control.reaching.k01;
        QVERIFY(k01 != before.reaching.k01);
        QTRY_VERIFY(w.appliedGeneration() >= w.lastPosted());
        QCOMPARE(w.applied().control.reaching.k01, k01);  // the Simulation's settings
        // The torque of the next step is the one the new gain gives, and not the old one's.
        w.setRunning(false);
        settle();
        const std::size_t n = w.history().samples().size();
        w.step();
        QTRY_COMPARE(w.history().samples().size(), n + 1);
        const Sample& s = w.history().samples().back();
        auto model = std::make_shared<ExactNominalModel>(w.applied().arm);
        ArmState x;
        x.q = Vec2(s.q[0], s.q[1]);
        x.dq = Vec2(s.dq[0], s.dq[1]);
        const ReferenceSample r = evaluateReference(w.applied().reference, s.t);
        const Vec2 now = makeController(w.applied().control, model)->compute(x, r, s.t).torque;
        const Vec2 old = makeController(before, model)->compute(x, r, s.t).torque;
        SA_COMPARE_NEAR(s.tau[0], now(0), 1e-12);
        SA_COMPARE_NEAR(s.tau[1], now(1), 1e-12);
        QVERIFY((old - now).norm() > 1e-6);
    }

    void refusedCombinationIsNamedAndUndone() {
        MainWindow w(false);
        w.useScenario(quickScenario());
        auto* alpha = w.controls().findChild<QDoubleSpinBox*>("nftsmc.alpha");
        QVERIFY(alpha);
        const double beta = w.controls().scenario().control.nftsmc.beta;
        const double was = alpha->value();
        alpha->setValue(beta - 0.2);  // α ≤ β violates eq. (9)'s condition
        QVERIFY2(w.controls().refusal().contains("nftsmc.alpha"),
                 qPrintable(w.controls().refusal()));
        QCOMPARE(alpha->value(), was);
        QCOMPARE(w.controls().scenario().control.nftsmc.alpha, was);
        alpha->setValue(was + 0.5);  // a valid value clears the message
        QVERIFY(w.controls().refusal().isEmpty());
    }

    void chartsGrowWhileRunningNotWhilePaused() {
        MainWindow w(false);
        w.useScenario(quickScenario());
        w.setRunning(true);
        QTRY_VERIFY(w.history().samples().size() > 20);
        w.refreshFrame();
        QVERIFY(w.charts().totalPoints() > 0);
        const double first = newestPlotted(w.charts());
        QVERIFY(first >= 0.0 && first <= w.history().samples().back().t);
        // Not a point count: once a run fills the decimation's columns the count stays
        // near its cap, however late a batch arrives. What must grow is the plotted time.
        // ChartPanel keeps at least 100 columns over the window, so once the run is one
        // such column past the first frame's newest point, the last column (always
        // plotted: its min and max) holds only samples the first frame did not have.
        const double column = MainWindow::kDefaultWindowSeconds / 100.0;
        QTRY_VERIFY(w.history().samples().back().t > first + column);
        w.refreshFrame();
        const double second = newestPlotted(w.charts());
        QVERIFY2(second > first, qPrintable(QString("newest plotted t %1 s, then %2 s")
                                                .arg(first, 0, 'g', 17)
                                                .arg(second, 0, 'g', 17)));
        QVERIFY(second <= w.history().samples().back().t);
        // Paused: no sample, no time and no chart point changes.
        w.setRunning(false);
        settle();
        w.refreshFrame();
        const std::size_t n = w.history().samples().size();
        const std::vector<QList<QPointF>> curves = plotted(w.charts());
        const double t = w.simTime();
        QTest::qWait(300);
        w.refreshFrame();
        QCOMPARE(w.history().samples().size(), n);
        QVERIFY(plotted(w.charts()) == curves);
        QCOMPARE(w.simTime(), t);
    }

    void stepAdvancesExactlyOneControlPeriod() {
        MainWindow w(false);
        Scenario s = quickScenario();
        s.loop.rate = 500.0;
        w.useScenario(s);
        settle();
        for (int k = 1; k <= 3; ++k) {
            const std::size_t n = w.history().samples().size();
            const double t = w.simTime();
            w.step();
            QTRY_COMPARE(w.history().samples().size(), n + 1);
            settle();
            QCOMPARE(w.history().samples().size(), n + 1);
            SA_COMPARE_NEAR(w.simTime() - t, 1.0 / 500.0, 1e-12);
        }
    }

    void exportWritesCsvAndImages() {
        MainWindow w(false);
        w.useScenario(quickScenario());
        settle();
        for (int k = 0; k < 25; ++k) w.step();
        QTRY_COMPARE(w.history().samples().size(), std::size_t(25));
        QTemporaryDir dir;
        QString error;
        const QString csv = dir.filePath("run.csv");
        QVERIFY2(ui::writeRunCsv(w.history().samples(), csv, &error), qPrintable(error));
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 26);  // the header and one row per recorded sample
        const qsizetype columns = lines[0].split(',').size();
        for (int i = 1; i < lines.size(); ++i) {
            const QStringList cells = lines[i].split(',');
            QCOMPARE(cells.size(), columns);
            bool ok = false;
            QCOMPARE(cells[0].toDouble(&ok), w.history().samples()[i - 1].t);
            QVERIFY(ok);
        }
        w.refreshFrame();
        w.charts().resize(800, 600);
        for (const char* type : {"png", "svg", "pdf"})
            QVERIFY2(ui::writeWidgetImage(w.charts(), dir.filePath(QString("c.") + type), &error),
                     qPrintable(error));
        QImage png(dir.filePath("c.png"));
        QCOMPARE(png.size(), QSize(800, 600));
        QVERIFY(QSvgRenderer(dir.filePath("c.svg")).isValid());
        QFile pdf(dir.filePath("c.pdf"));
        QVERIFY(pdf.open(QIODevice::ReadOnly) && pdf.read(5) == "%PDF-");
        QVERIFY(!ui::writeWidgetImage(w.charts(), dir.filePath("c.bmpx"), &error));
        // writePlots: the same charts (the five of every law), one PNG and one SVG each.
        const QString plots = dir.filePath("plots");
        QVERIFY2(ui::writePlots(w.history().samples(), plots, &error), qPrintable(error));
        for (int c = 0; c < ui::ChartPanel::State; ++c) {
            const QString stem =
                QDir(plots).filePath(ui::ChartPanel::stem(ui::ChartPanel::Chart(c)));
            QVERIFY2(!QImage(stem + ".png").isNull(), qPrintable(stem));
            QVERIFY2(QSvgRenderer(stem + ".svg").isValid(), qPrintable(stem));
        }
    }

    void theInitialStateShowsAtStart() {
        MainWindow w(false);  // the default scenario, never stepped
        const Scenario s;
        auto* arm = w.findChild<ui::ArmView*>();
        auto* fuzzy = w.findChild<ui::FuzzyView*>();
        QVERIFY(arm && fuzzy);
        settle();  // the worker's first batch
        w.refreshFrame();
        QVERIFY(arm->hasSample());
        QCOMPARE(arm->sample().t, 0.0);
        QCOMPARE(arm->sample().q[0], s.initial.q1);
        QCOMPARE(arm->sample().q[1], s.initial.q2);
        QCOMPARE(fuzzy->inputs(), std::make_pair(s.initial.q1, s.initial.q2));
    }

    void resetShowsTheInitialStateEverywhere() {
        Scenario s = quickScenario();
        s.initial.q1 = 0.3;
        s.initial.q2 = -0.4;
        const std::pair<double, double> q0(0.3, -0.4);
        MainWindow w(false);
        w.useScenario(s);
        auto* arm = w.findChild<ui::ArmView*>();
        auto* fuzzy = w.findChild<ui::FuzzyView*>();
        settle();
        w.refreshFrame();
        QVERIFY(arm->hasSample());
        QCOMPARE(arm->sample().t, 0.0);
        QCOMPARE(std::make_pair(arm->sample().q[0], arm->sample().q[1]), q0);
        QCOMPARE(fuzzy->inputs(), q0);
        w.setRunning(true);
        QTRY_VERIFY(w.simTime() > 0.3);
        w.setRunning(false);
        settle();
        w.refreshFrame();
        QVERIFY(arm->sample().t > 0.2);
        QVERIFY(fuzzy->inputs() != q0);
        w.reset();
        settle();
        w.refreshFrame();
        QCOMPARE(w.simTime(), 0.0);
        QVERIFY(w.history().empty());
        QVERIFY(arm->hasSample());
        QCOMPARE(arm->sample().t, 0.0);
        QCOMPARE(std::make_pair(arm->sample().q[0], arm->sample().q[1]), q0);
        QCOMPARE(fuzzy->inputs(), q0);
    }

    void runEndsAtItsDuration() {
        Scenario s = quickScenario();
        s.loop.duration = 0.3;
        Simulation alone(s, 0);  // the headless run's loop
        alone.runToEnd();
        MainWindow w(false);
        w.useScenario(s);
        w.setSpeed(ui::SimulationWorker::kAsFastAsPossible);
        auto* run = w.findChild<QAction*>("run");
        QVERIFY(run);
        // It says what a click does, with no tick beside it in the menu ("✓ Pause").
        QVERIFY(!run->isCheckable() && !run->isChecked());
        run->trigger();
        QCOMPARE(run->text(), QString("Pause"));
        QVERIFY(!run->isChecked());
        // The button returns to Run by itself, and says the run is over.
        QTRY_COMPARE(run->text(), QString("Run"));
        QVERIFY(!run->isEnabled());
        QCOMPARE(qint64(w.history().samples().size()), qint64(alone.stepCount()));
        QCOMPARE(w.history().samples().back().t, alone.lastSample().t);
        QCOMPARE(w.simTime(), alone.time());
        // Space or a click does not take it further; Reset starts it again.
        w.setRunning(true);
        QTest::qWait(100);
        QCOMPARE(qint64(w.history().samples().size()), qint64(alone.stepCount()));
        w.reset();
        QTRY_VERIFY(run->isEnabled());
        QTRY_COMPARE(w.simTime(), 0.0);
    }

    void keysWorkWhateverHasFocus() {
        MainWindow w(false);
        w.useScenario(quickScenario());
        // Shortcuts need an active window; the offscreen platform says this on show().
        QTest::ignoreMessage(QtWarningMsg, "This plugin does not support propagateSizeHints()");
        w.show();
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        settle();
        auto* window = w.findChild<QDoubleSpinBox*>("timeWindow");
        auto* gain = w.controls().findChild<QDoubleSpinBox*>("nftsmc.k1");
        QVERIFY(window && gain);
        for (QDoubleSpinBox* field : {window, gain}) {
            field->setFocus();
            QVERIFY(field->hasFocus());
            const QString text = field->text();
            // Space runs and pauses, and types nothing into the number.
            QTest::keyClick(field, Qt::Key_Space);
            QVERIFY2(w.worker().running(), qPrintable(field->objectName()));
            QTest::keyClick(field, Qt::Key_Space);
            QVERIFY(!w.worker().running());
            QCOMPARE(field->text(), text);
            QVERIFY(field->hasFocus());
            settle();
            // Ctrl+. steps ("." is the field's decimal point), Ctrl+R resets.
            const std::size_t n = w.history().samples().size();
            QTest::keyClick(field, Qt::Key_Period, Qt::ControlModifier);
            QTRY_COMPARE(w.history().samples().size(), n + 1);
            QTest::keyClick(field, Qt::Key_R, Qt::ControlModifier);
            QTRY_VERIFY(w.history().empty());
            QCOMPARE(field->text(), text);
            // Esc leaves the field; "." then steps.
            QTest::keyClick(field, Qt::Key_Escape);
            QVERIFY(!field->hasFocus());
            QTest::keyClick(&w, Qt::Key_Period);
            QTRY_COMPARE(w.history().samples().size(), std::size_t(1));
            w.reset();
            QTRY_VERIFY(w.history().empty());
        }
        // The other editors take no Space of their own.
        for (QWidget* editor :
             {static_cast<QWidget*>(w.findChild<QComboBox*>("speed")),
              static_cast<QWidget*>(w.controls().findChild<QSlider*>("nftsmc.k1/slider"))}) {
            QVERIFY(editor);
            editor->setFocus();
            QTest::keyClick(editor, Qt::Key_Space);
            QVERIFY2(w.worker().running(), qPrintable(editor->objectName()));
            QTest::keyClick(editor, Qt::Key_Space);
            QVERIFY(!w.worker().running());
        }
        // In a field "." is typed, not a step.
        settle();
        const std::size_t n = w.history().samples().size();
        window->setFocus();
        window->selectAll();
        QTest::keyClicks(window, "2.5");
        QCOMPARE(window->value(), 2.5);
        settle();
        QCOMPARE(w.history().samples().size(), n);
    }

    void closingMidRunEndsTheWorker() {
        auto* w = new MainWindow(false);
        w->useScenario(quickScenario());
        w->setRunning(true);
        QTRY_VERIFY(w->history().samples().size() > 50);
        QPointer<ui::SimulationWorker> worker(&w->worker());
        QVERIFY(w->close());
        QVERIFY(worker.isNull());  // deleted in its thread, which has ended
        delete w;
    }
    void applicationIconIsEmbedded() {
        // The window's icon is the packaging's SVG, compiled into the binary.
        QSvgRenderer svg(QStringLiteral(":/icons/io.github.slidingarm.slidingarm.svg"));
        QVERIFY(svg.isValid());
        QVERIFY(svg.defaultSize().width() > 0);
    }

    // A law with state of its own (the adaptive fsmc, sta's integral) gets a chart of
    // its norm per joint beside the positions, drawing the samples' stateNorm; a
    // stateless law hides it.
    void theLawsOwnStateHasAChart() {
        MainWindow w(false);
        ui::ChartPanel& charts = w.charts();
        ui::Plot& state = charts.plot(ui::ChartPanel::State);
        Scenario s = quickScenario();
        s.control.controller.kind = ControllerKind::Fsmc;
        w.useScenario(s);
        w.setRunning(true);
        QTRY_VERIFY(w.history().samples().size() > 300);
        w.setRunning(false);
        settle();
        w.refreshFrame();
        QVERIFY(charts.showsState());
        QVERIFY(!state.widget()->isHidden());
        QCOMPARE(state.title(), "Adaptive parameters ‖θ‖");
        // The curve is the history's stateNorm of joint 1: its last point is the last sample's.
        const QList<QPointF> curve = state.points(0);
        QVERIFY(!curve.isEmpty());
        const Sample& last = w.history().samples().back();
        QVERIFY(last.stateNorm[0] > 0.0);
        QCOMPARE(curve.back().y(), last.stateNorm[0]);

        s.control.controller.kind = ControllerKind::Sta;
        w.useScenario(s);
        w.step();
        QTRY_VERIFY(w.applied().control.controller.kind == ControllerKind::Sta);
        settle();
        QCOMPARE(state.title(), "Integral term |v|");

        s.control.controller.kind = ControllerKind::NftsmcT2;
        w.useScenario(s);
        w.step();
        QTRY_VERIFY(w.applied().control.controller.kind == ControllerKind::NftsmcT2);
        settle();
        QVERIFY(!charts.showsState());
        QVERIFY(state.widget()->isHidden());
    }

    // The phase plane draws the running law's surface S = 0 (its points satisfy the
    // law's own S to rounding) and the S chart the boundary layer ±φ, which a sign
    // switching function does not have.
    void theSurfaceAndTheBoundaryLayerAreDrawn() {
        MainWindow w(false);
        Scenario s = quickScenario();  // nftsmc, sat, φ = 0.01
        w.useScenario(s);
        w.setRunning(true);
        QTRY_VERIFY(w.history().samples().size() > 300);
        w.setRunning(false);
        settle();
        w.refreshFrame();
        const ui::Plot& phase = w.charts().plot(ui::ChartPanel::Phase);
        const QList<QPointF> surface = phase.points(2);
        QVERIFY(surface.size() > 20);
        const ControllerEntry& law = controllerEntry(ControllerKind::Nftsmc);
        for (const QPointF& p : surface)
            QVERIFY(std::abs(law.surface(w.applied().control, p.x(), p.y())) < 1e-9);
        const ui::Plot& sliding = w.charts().plot(ui::ChartPanel::Sliding);
        const QList<QPointF> band = sliding.points(2);
        QCOMPARE(band.size(), 5);
        QCOMPARE(band[0].y(), s.control.controller.boundaryLayer);
        QCOMPARE(band[2].y(), -s.control.controller.boundaryLayer);

        s.control.controller.switching = SwitchingKind::Sign;
        w.useScenario(s);
        w.step();
        QTRY_VERIFY(w.applied().control.controller.switching == SwitchingKind::Sign);
        settle();
        w.refreshFrame();
        QVERIFY(w.charts().plot(ui::ChartPanel::Sliding).points(2).isEmpty());
    }
};

QTEST_MAIN(TestWindow)
#include "test_window.moc"
