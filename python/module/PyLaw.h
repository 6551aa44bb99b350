#pragma once
/// @file PyLaw.h
/// A control law written in Python, behind the core's Controller interface: each control
/// step calls the law's compute(t, q, dq, qd, dqd, ddqd) with the GIL taken, so Python
/// laws never run in parallel (built-in laws still do).

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "control/Controller.h"
#include "control/ExternalLaws.h"

namespace sa::py {

/// Registers a Python law under `name` with the core (ExternalLaws.h): for each run,
/// factory(**gains) builds the law, gains named as `gains` and valued from
/// ControlParams::external; the gains are scenario fields "name.gain" to sweep and tune. The law is
/// an object with compute(...) (and an optional reset()), or a callable taken as compute itself.
/// Returns the law's kind.
ControllerKind registerPythonLaw(const std::string& name, const std::string& title,
                                 std::vector<ExternalGain> gains, pybind11::object factory);

}  // namespace sa::py
