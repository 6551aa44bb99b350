// The window's background job: the work runs off the window's thread, its progress and
// its end come back as signals, a stop reaches it through its token, and a job stopped
// and waited for says nothing more.
#include <QCoreApplication>
#include <QSignalSpy>
#include <QTest>
#include <QThread>

#include <atomic>
#include <chrono>
#include <thread>

#include "tools/BackgroundJob.h"

using namespace sa;
using namespace sa::ui;

namespace {
// Reports progress until stopped.
void untilStopped(const StopToken& stop, const BackgroundJob::Progress& progress) {
    for (std::size_t i = 1; !stop.requested(); ++i) {
        progress(i);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
}
}  // namespace

class TestBackgroundJob : public QObject {
    Q_OBJECT
  private slots:
    void theWorkRunsElsewhereAndEnds() {
        BackgroundJob job;
        QSignalSpy ended(&job, &BackgroundJob::finished);
        QSignalSpy progressed(&job, &BackgroundJob::progressed);
        std::atomic<bool> elsewhere{false};
        QThread* window = QThread::currentThread();
        QVERIFY(job.start([&](const StopToken&, const BackgroundJob::Progress& progress) {
            elsewhere = QThread::currentThread() != window;
            progress(7);
        }));
        QVERIFY(job.running());
        QVERIFY(!job.start([](const StopToken&, const BackgroundJob::Progress&) {}));
        QVERIFY(ended.wait(10000));
        QVERIFY(elsewhere);
        QVERIFY(!job.running());
        QCOMPARE(job.done(), std::size_t(7));
        QCOMPARE(progressed.count(), 1);
    }

    void aStopReachesTheWorkAndTheEndFollows() {
        BackgroundJob job;
        QSignalSpy ended(&job, &BackgroundJob::finished);
        QVERIFY(job.start(untilStopped));
        QTRY_VERIFY_WITH_TIMEOUT(job.done() >= 3, 10000);
        job.requestStop();
        QVERIFY(ended.wait(10000));
        QVERIFY(!job.running());
    }

    void aJobWaitedForSaysNothingMore() {
        BackgroundJob job;
        QSignalSpy ended(&job, &BackgroundJob::finished);
        QVERIFY(job.start(untilStopped));
        QTRY_VERIFY_WITH_TIMEOUT(job.done() >= 1, 10000);
        job.stopAndWait();
        QVERIFY(!job.running());
        QTest::qWait(50);
        QCOMPARE(ended.count(), 0);
        // and it starts again, with a token of its own
        std::atomic<bool> stopped{true};
        QVERIFY(job.start([&](const StopToken& stop, const BackgroundJob::Progress&) {
            stopped = stop.requested();
        }));
        QVERIFY(ended.wait(10000));
        QCOMPARE(ended.count(), 1);
        QVERIFY(!stopped);
    }
};

QTEST_GUILESS_MAIN(TestBackgroundJob)
#include "test_background_job.moc"
