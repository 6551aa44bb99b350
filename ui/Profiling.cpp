#include "Profiling.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSlider>
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "ControlPanel.h"
#include "MainWindow.h"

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

}  // namespace

FrameProfile profileFrames(MainWindow& w, double seconds) {
    FrameProfile p;
    w.setSynchronousFrames(true);
    const double t0 = w.simTime();
    w.setRunning(true);
    QElapsedTimer wall;
    wall.start();
    serve(seconds * 1e3);
    p.wallSeconds = wall.nsecsElapsed() * 1e-9;
    w.setRunning(false);
    p.simSeconds = w.simTime() - t0;
    p.frameMs = w.frameTimes();
    p.deferredPaintMs = w.deferredPaintTimes();
    w.setSynchronousFrames(false);
    return p;
}

void printFrameProfile(const FrameProfile& p) {
    printStats("frame time", p.frameMs);
    printStats("deferred repaints between frames", p.deferredPaintMs);
    std::printf("frames per second: %.1f over %.2f s wall (%.2f s simulated)\n",
                double(p.frameMs.size()) / std::max(p.wallSeconds, 1e-9), p.wallSeconds,
                p.simSeconds);
}

LatencyProfile profileLatency(MainWindow& w, int changes) {
    using Clock = std::chrono::steady_clock;
    LatencyProfile p;
    auto* slider = w.controls().findChild<QSlider*>("reaching.k01/slider");
    if (!slider) return p;
    w.setRunning(true);
    serve(300);
    for (int i = 0; i < changes; ++i) {
        const Clock::time_point moved = Clock::now();
        slider->setValue(slider->value() == 100 ? 120 : 100);
        const quint64 gen = w.lastPosted();
        // Wait for the window to see it; the worker stamps when its loop took it.
        while (w.appliedGeneration() < gen && Clock::now() - moved < std::chrono::seconds(2))
            QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
        const auto seen = Clock::now();
        if (const auto at = w.worker().appliedAt(gen)) {
            p.toTorqueMs.push_back(std::chrono::duration<double, std::milli>(*at - moved).count());
            p.toWindowMs.push_back(std::chrono::duration<double, std::milli>(seen - moved).count());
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

}  // namespace sa::ui
