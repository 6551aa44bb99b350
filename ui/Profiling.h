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

}  // namespace sa::ui
