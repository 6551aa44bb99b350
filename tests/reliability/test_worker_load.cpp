// Load: 100,000 setting changes posted to a running SimulationWorker (the loop
// keeps stepping, the latest wins, memory stays bounded), and 650 simulated
// seconds as fast as possible in an offscreen window (the chart buffers and the
// run history stay within their bounds).
#include <QDir>
#include <QFile>
#include <QStandardPaths>
#include <QTest>

#include <algorithm>

#include "WindowTest.h"
#include "plot/ChartPanel.h"
#include "plot/Plot.h"
#include "runs/RunHistory.h"
#include "window/MainWindow.h"
#include "worker/SimulationThread.h"

using namespace sa;

namespace {

// Resident memory of this process, KiB (Linux).
long residentKiB() {
    QFile f("/proc/self/status");
    if (!f.open(QIODevice::ReadOnly)) return -1;
    for (const QByteArray& line : f.readAll().split('\n'))
        if (line.startsWith("VmRSS:")) return line.mid(6).trimmed().split(' ').value(0).toLong();
    return -1;
}

// Exact-model NFTSMC on the RK4 plant, for a day: it never finishes during a test.
Scenario endless() {
    Scenario s = test::quickScenario();
    s.loop.duration = 86'400.0;
    s.loop.rate = 1000.0;
    return s;
}

// The k1 posted with generation g: each generation's value differs from its neighbours'.
double k1Of(quint64 g) {
    return 1.0 + 1e-3 * double(g % 1000);
}

}  // namespace

class TestWorkerLoad : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { test::useTestPaths(); }

    void hundredThousandSettingChanges() {
        constexpr quint64 kChanges = 100'000;
        Scenario s = endless();
        ui::SimulationThread thread(s);
        ui::SimulationWorker* w = thread.worker();
        long steps = 0;
        quint64 generation = 0;
        double appliedK1 = 0.0;
        int torn = 0;
        QObject context;  // receives in this thread
        connect(w, &ui::SimulationWorker::batchReady, &context, [&](const ui::SampleBatch& b) {
            steps = b.steps;
            generation = b.generation;
            appliedK1 = b.runs.front().applied.control.nftsmc.k1;
            // The settings a batch reports are those of its generation, never a mix.
            if (b.generation > 0 && appliedK1 != k1Of(b.generation)) ++torn;
        });
        connect(w, &ui::SimulationWorker::settingsRefused, &context,
                [](const QString& m) { QFAIL(qPrintable(m)); });
        thread.start();
        // Real time: the batches stay small, so memory measures the mailbox.
        w->setSpeed(1.0);
        w->setRunning(true);
        QTRY_VERIFY(steps > 0);

        const long before = residentKiB();
        for (quint64 i = 1; i <= kChanges; ++i) {
            s.control.nftsmc.k1 = k1Of(i);
            QCOMPARE(w->submit(s), i);
            if (i % 10'000 == 0) {
                // The loop keeps stepping while the settings pour in.
                const long mark = steps;
                QTRY_VERIFY(steps > mark);
            }
        }
        const long after = residentKiB();
        // The latest wins: the loop ends up on the last generation's value.
        QTRY_COMPARE(generation, kChanges);
        QCOMPARE(appliedK1, k1Of(kChanges));
        QCOMPARE(torn, 0);
        const long mark = steps;
        QTRY_VERIFY(steps > mark);
        // One pending scenario at most: had every change been queued, memory would
        // grow by 100,000 scenarios; allow a tenth of that for allocator noise.
        const long queuedKiB = long(kChanges * sizeof(Scenario) / 1024);
        qInfo("sizeof(Scenario) = %zu B; resident %ld -> %ld KiB (all queued: +%ld KiB)",
              sizeof(Scenario), before, after, queuedKiB);
        QVERIFY2(after - before < queuedKiB / 10,
                 qPrintable(QString("grew by %1 KiB").arg(after - before)));
    }

    void tenMinutesOffscreenStayWithinTheBuffers() {
        Scenario s = endless();
        s.loop.duration = 650.0;  // past RunHistory's cap of 10 min at 1 kHz
        ui::MainWindow win(false);
        win.show();
        QVERIFY(QTest::qWaitForWindowExposed(&win));
        win.useScenario(s);
        win.setSpeed(ui::SimulationWorker::kAsFastAsPossible);
        win.setRunning(true);

        ui::ChartPanel& charts = win.charts();
        // The decimation's bound: at most two points per 2-px column for the time
        // charts (10 series), and maxPoints + 1 per phase-plane curve (2 series).
        auto bound = [&] {
            const int columns =
                std::max(100, charts.plot(ui::ChartPanel::Positions).widget()->width() / 2);
            const int phase = std::max(200, charts.plot(ui::ChartPanel::Phase).widget()->width());
            return qsizetype(10 * 2 * columns + 2 * (phase + 1));
        };
        qsizetype maxPoints = 0;
        std::size_t maxHistory = 0;
        int frames = 0;
        // The worker pauses by itself every 10 simulated seconds; each pause is a
        // frame to check, so the checks do not depend on how fast this machine is.
        for (double t = 10.0; t <= s.loop.duration + 1e-9; t += 10.0) {
            win.setStopTime(t);
            win.setRunning(true);
            QTRY_VERIFY_WITH_TIMEOUT(win.simTime() >= t - 2e-3, 60'000);
            win.refreshFrame();
            ++frames;
            maxPoints = std::max(maxPoints, charts.totalPoints());
            maxHistory = std::max(maxHistory, win.history().samples().size());
            QVERIFY2(charts.totalPoints() <= bound(), qPrintable(QString("%1 points > %2 at t = %3")
                                                                     .arg(charts.totalPoints())
                                                                     .arg(bound())
                                                                     .arg(win.simTime())));
            QVERIFY(win.history().samples().size() <= win.history().cap());
        }
        qInfo("%d frames; at most %lld chart points (bound %lld), %zu history samples (cap %zu)",
              frames, qlonglong(maxPoints), qlonglong(bound()), maxHistory, win.history().cap());
        QCOMPARE(frames, 65);
        QVERIFY(maxPoints > 0);
        // The history kept scrolling past its cap: it dropped its oldest half and
        // still ends at the run's last step.
        QVERIFY(win.history().truncated());
        QCOMPARE(win.history().samples().size() <= win.history().cap(), true);
        QVERIFY(qAbs(win.history().samples().back().t - (s.loop.duration - 1e-3)) < 1e-6);
        QVERIFY(win.history().samples().front().t > 0.0);
    }
};

QTEST_MAIN(TestWorkerLoad)
#include "test_worker_load.moc"
