#pragma once
/// @file Snapshot.h
/// A run frozen between two control steps: everything a Simulation needs to go on from
/// there exactly as it would have (docs/model.md §9).

#include <cstddef>
#include <string>
#include <vector>

#include "sim/Metrics.h"
#include "sim/Sample.h"
#include "sim/Scenario.h"

namespace sa {

/// The state of a Simulation after `step` control steps, as a value. The reference is a
/// function of t and the scenario and needs nothing of its own; the
/// recorded history is not part of it (it belongs to whoever keeps the run).
struct Snapshot {
    Scenario scenario;                ///< the settings the loop runs (the active ones)
    double t = 0.0;                   ///< s, = step × dt
    long step = 0;                    ///< control steps taken
    bool diverged = false;            ///< the run stopped at its divergence guard
    std::string message;              ///< why, when diverged
    std::vector<double> plant;        ///< Plant::saveState()
    std::vector<double> controller;   ///< Controller::saveState()
    std::vector<double> sensor;       ///< Sensor::saveState(): noise stream, filter, delay line
    std::vector<double> actuator;     ///< Actuator::saveState(): the drive's output
    std::vector<double> disturbance;  ///< DisturbanceSource::saveState(): the noise's state
    Metrics metrics;                  ///< the accumulators, as after `step` steps
    Sample last;                      ///< the sample of step `step` (the initial one at 0)

    /// Bytes this snapshot holds, its heap parts included.
    [[nodiscard]] std::size_t bytes() const {
        return sizeof(Snapshot) + message.capacity() +
               (plant.capacity() + controller.capacity() + sensor.capacity() + actuator.capacity() +
                disturbance.capacity()) *
                   sizeof(double);
    }
};

}  // namespace sa
