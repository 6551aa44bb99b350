#pragma once
/// @file Profiling.h
/// Figures for the README, measured in the running window: frame times and the
/// latency from a gain change to the torque it shapes.

#include <vector>

namespace sa::ui {

class MainWindow;

/// Frame statistics, ms; fps = frames / wall seconds.
struct FrameProfile {
    std::vector<double> frameMs;
    /// Each frame's parts, ms: the window's refresh (decimation, every chart's curves and
    /// axes, the views' state), the charts handing their changes to their views, and the
    /// synchronous paint of the window's dirty region.
    std::vector<double> refreshMs, flushMs, paintMs;
    std::vector<double> deferredPaintMs;  ///< Qt's queued repaints outside the frames
    double wallSeconds = 0.0;
    double simSeconds = 0.0;
};

/// Runs the window at its speed for `seconds` of wall time with every chart live,
/// each frame painted synchronously so its whole cost is timed.
FrameProfile profileFrames(MainWindow& w, double seconds);
void printFrameProfile(const FrameProfile& p);

/// Wall ms from a gain slider move to the control step that uses the new gain
/// (the applied torque), and to the batch that shows it in the window.
struct LatencyProfile {
    std::vector<double> toTorqueMs, toWindowMs;
};
LatencyProfile profileLatency(MainWindow& w, int changes);
void printLatencyProfile(const LatencyProfile& p);

/// Wall ms from Compare with… (a run of the next law added beside the running set,
/// from t = 0) to the batch that shows it caught up, in the lockstep; each added run is
/// removed again before the next. lagSeconds: the set's sim time when each was added;
/// workerWallMs and workerCpuMs: the worker's own account (SimulationWorker::caughtUp),
/// from taking the new run in to its joining the lockstep.
struct CatchUpProfile {
    std::vector<double> wallMs, lagSeconds, workerWallMs, workerCpuMs;
};
CatchUpProfile profileCatchUp(MainWindow& w, int count);
void printCatchUpProfile(const CatchUpProfile& p);

}  // namespace sa::ui
