#include "PyRun.h"

namespace sa::py {

RunOutput runScenario(const Scenario& s) {
    RunOutput out;
    out.samples.reserve(static_cast<std::size_t>(s.loop.stepCount()) + 1);
    out.result = simulate(s, [&](const Sample& x) { out.samples.push_back(x); });
    return out;
}

}  // namespace sa::py
