#include "window/Profiling.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEvent>
#include <QSlider>
#include <QTimer>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

#include "control/ControllerRegistry.h"
#include "plot/ChartPanel.h"
#include "run/RunSet.h"
#include "settings/ControlPanel.h"
#include "window/MainWindow.h"

namespace sa::ui {

namespace {

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const auto i = static_cast<std::size_t>(p * double(v.size() - 1) + 0.5);
    return v[std::min(i, v.size() - 1)];
}

void printStats(const char* what, const std::vector<double>& v) {
    std::printf("%s: n = %zu, p50 = %.2f ms, p95 = %.2f ms, max = %.2f ms\n", what, v.size(),
                percentile(v, 0.5), percentile(v, 0.95),
                v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()));
}

// Serves the event loop for ms of wall time.
void serve(double ms) {
    QElapsedTimer t;
    t.start();
    while (t.nsecsElapsed() * 1e-6 < ms) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
}

// Times the window's frames while it lives. It drives the frames itself, at the
// window's rate, and paints each one synchronously: what a frame changed is laid
// out, drawn and timed at once -- pending layouts (the status bar's), then the
// charts hand their queued changes to their views (a chart scene's repaint is
// otherwise queued past the frame, and went untimed), then the update request Qt
// would send at its next paint draws the window's whole dirty region (the charts,
// the arm, the fuzzy view, the status bar), each once. As an event filter on the
// window it times the repaints Qt still queues between frames.
class FrameProbe : public QObject {
  public:
    explicit FrameProbe(MainWindow& w) : w_(w) {
        w_.setAutoRefresh(false);
        w_.installEventFilter(this);
        connect(&timer_, &QTimer::timeout, this, &FrameProbe::frame);
        timer_.start(MainWindow::kFrameMs);
    }
    ~FrameProbe() override {
        w_.removeEventFilter(this);
        w_.setAutoRefresh(true);
    }
    FrameProbe(const FrameProbe&) = delete;
    FrameProbe& operator=(const FrameProbe&) = delete;

    std::vector<double> frameMs, refreshMs, flushMs, paintMs, deferredMs;

  protected:
    bool eventFilter(QObject* watched, QEvent* e) override {
        if (timing_ || watched != &w_ || e->type() != QEvent::UpdateRequest) return false;
        // A repaint Qt queued between frames: delivered here, in its place, to time it.
        QElapsedTimer t;
        t.start();
        timing_ = true;  // the request passes this filter the second time
        QCoreApplication::sendEvent(watched, e);
        timing_ = false;
        deferredMs.push_back(t.nsecsElapsed() * 1e-6);
        return true;
    }

  private:
    void frame() {
        QElapsedTimer t;
        t.start();
        if (!w_.refreshFrame()) return;
        const qint64 refreshed = t.nsecsElapsed();
        // Whatever repaints the layouts and the charts' flush send on their own
        // belong to the frame, as does the update request that draws it.
        timing_ = true;
        QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
        w_.charts().flushChanges();
        const qint64 flushed = t.nsecsElapsed();
        QEvent update(QEvent::UpdateRequest);
        QCoreApplication::sendEvent(&w_, &update);
        timing_ = false;
        const qint64 painted = t.nsecsElapsed();
        frameMs.push_back(painted * 1e-6);
        refreshMs.push_back(refreshed * 1e-6);
        flushMs.push_back((flushed - refreshed) * 1e-6);
        paintMs.push_back((painted - flushed) * 1e-6);
    }

    MainWindow& w_;
    QTimer timer_;
    bool timing_ = false;
};

}  // namespace

FrameProfile profileFrames(MainWindow& w, double seconds) {
    FrameProfile p;
    FrameProbe probe(w);
    const double t0 = w.simTime();
    w.setRunning(true);
    QElapsedTimer wall;
    wall.start();
    serve(seconds * 1e3);
    p.wallSeconds = wall.nsecsElapsed() * 1e-9;
    w.setRunning(false);
    p.simSeconds = w.simTime() - t0;
    p.frameMs = std::move(probe.frameMs);
    p.refreshMs = std::move(probe.refreshMs);
    p.flushMs = std::move(probe.flushMs);
    p.paintMs = std::move(probe.paintMs);
    p.deferredPaintMs = std::move(probe.deferredMs);
    return p;
}

void printFrameProfile(const FrameProfile& p) {
    printStats("frame time", p.frameMs);
    printStats("  refresh (decimation, curves, axes, views)", p.refreshMs);
    printStats("  charts' changes handed to their views", p.flushMs);
    printStats("  paint", p.paintMs);
    printStats("deferred repaints between frames", p.deferredPaintMs);
    std::printf("frames per second: %.1f over %.2f s wall (%.2f s simulated)\n",
                double(p.frameMs.size()) / std::max(p.wallSeconds, 1e-9), p.wallSeconds,
                p.simSeconds);
}

LatencyProfile profileLatency(MainWindow& w, int changes) {
    using Clock = SampleBatch::Clock;
    LatencyProfile p;
    auto* slider = w.controls().findChild<QSlider*>("reaching.k01/slider");
    if (!slider) return p;
    // Each batch says when the loop applied its generation; the window takes the
    // batch just before this receiver does.
    quint64 awaited = 0;
    std::optional<Clock::time_point> applied, seen;
    QObject probe;
    QObject::connect(&w.worker(), &SimulationWorker::batchReady, &probe, [&](const SampleBatch& b) {
        if (awaited == 0 || b.generation < awaited || seen) return;
        seen = Clock::now();
        applied = b.appliedAt;
    });
    w.setRunning(true);
    serve(300);
    for (int i = 0; i < changes; ++i) {
        const Clock::time_point moved = Clock::now();
        seen.reset();
        slider->setValue(slider->value() == 100 ? 120 : 100);
        awaited = w.lastPosted();
        while (!seen && Clock::now() - moved < std::chrono::seconds(2))
            QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
        if (seen) {
            p.toTorqueMs.push_back(
                std::chrono::duration<double, std::milli>(*applied - moved).count());
            p.toWindowMs.push_back(
                std::chrono::duration<double, std::milli>(*seen - moved).count());
        }
        serve(37);  // changes at an odd interval, out of step with the loop's ticks
    }
    w.setRunning(false);
    return p;
}

void printLatencyProfile(const LatencyProfile& p) {
    printStats("slider -> applied torque", p.toTorqueMs);
    printStats("slider -> window shows it", p.toWindowMs);
}

CatchUpProfile profileCatchUp(MainWindow& w, int count) {
    CatchUpProfile p;
    const auto laws = allControllers();
    auto isNew = [](const std::vector<int>& before, int id) {
        return std::find(before.begin(), before.end(), id) == before.end();
    };
    QObject probe;
    QObject::connect(&w.worker(), &SimulationWorker::caughtUp, &probe,
                     [&](int, double wallMs, double cpuMs) {
                         p.workerWallMs.push_back(wallMs);
                         p.workerCpuMs.push_back(cpuMs);
                     });
    w.setRunning(true);
    serve(300);
    for (int i = 0; i < count; ++i) {
        std::vector<int> before;
        for (const RunView& r : w.runs().runs()) before.push_back(r.id);
        if (before.size() >= RunSet::kMaxRuns) {
            std::fprintf(stderr, "slidingarm gui: %zu runs, no room to add one\n", before.size());
            break;
        }
        const double lag = w.simTime();
        QElapsedTimer wall;
        wall.start();
        w.addRun(laws[std::size_t(i) % laws.size()]);
        int added = 0;
        bool caughtUp = false;
        while (!caughtUp && wall.elapsed() < 60'000) {
            QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
            for (const RunView& r : w.runs().runs())
                if (isNew(before, r.id)) added = r.id, caughtUp = r.steps > 0 && !r.lagging;
        }
        if (caughtUp) {
            p.wallMs.push_back(wall.nsecsElapsed() * 1e-6);
            p.lagSeconds.push_back(lag);
        }
        if (added) {
            w.removeRun(added);
            while (w.runs().find(added) && wall.elapsed() < 70'000)
                QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
        }
        serve(200);
    }
    w.setRunning(false);
    return p;
}

void printCatchUpProfile(const CatchUpProfile& p) {
    printStats("run added -> caught up, as the window sees it", p.wallMs);
    printStats("  the worker's wall time", p.workerWallMs);
    printStats("  the worker's CPU time", p.workerCpuMs);
    if (!p.lagSeconds.empty())
        std::printf("added at t = %.2f ... %.2f s of the set's sim time\n",
                    *std::min_element(p.lagSeconds.begin(), p.lagSeconds.end()),
                    *std::max_element(p.lagSeconds.begin(), p.lagSeconds.end()));
}

}  // namespace sa::ui
