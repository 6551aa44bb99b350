#include "run/Runner.h"

#include <cstdio>
#include <limits>
#include <string>

#include "control/ControllerRegistry.h"
#include "run/Interrupt.h"
#include "sim/Reference.h"

namespace sa {

RunResult simulate(const Scenario& s, const std::function<void(const Sample&)>& onSample,
                   const StopToken& stop, const RunLimits& limits) {
    // The CLI streams samples itself, so the core's recorder keeps none (cap 0):
    // a long run costs no memory.
    Simulation sim(s, 0);
    RunResult r;
    r.scenario = s;
    r.totalSteps = sim.totalSteps();
    r.durationNote = s.loop.roundingNote();

    const Vec2 q0{s.initial.q1, s.initial.q2}, dq0{s.initial.dq1, s.initial.dq2};
    const ReferenceSample ref0 = evaluateReference(s.reference, 0.0, q0);
    // Eqs. (21)-(23) bound the reaching time of the nftsmc surface: a law that does not
    // slide on it (ctc, smc, ...) has no such bound, whatever the nftsmc gains say.
    const ControllerKind law = s.control.controller.kind;
    for (int j = 0; j < 2; ++j) {
        if (controllerEntry(law).reads(sectionsOf<&ControlParams::nftsmc>())) {
            r.bounds[j] = finiteTimeBound(s.control.nftsmc, s.control.reaching, q0[j] - ref0.q[j],
                                          dq0[j] - ref0.dq[j]);
        } else {
            r.bounds[j].tc = std::numeric_limits<double>::infinity();
            r.bounds[j].note = std::string(toString(law)) +
                               " does not use the nftsmc surface, which the bound is about";
        }
    }

    const std::optional<LimitWatch> watch =
        limits.any() ? std::optional<LimitWatch>(std::in_place, limits, sim.totalSteps(), sim.dt())
                     : std::nullopt;
    while (!sim.finished()) {
        if (const int why = stop.reason()) {
            r.interruptedBy = why;
            break;
        }
        const long before = sim.stepCount();
        const Sample& sample = sim.step();
        if (onSample && sim.stepCount() > before) onSample(sample);
        if (sim.status() == RunStatus::Diverged || sim.stepCount() == before) break;
        // The last step's figures are the whole run's: nothing is left to save.
        if (watch && !sim.finished()) {
            r.overLimit = watch->check(sim.metrics(), sim.time());
            if (r.overLimit) break;
        }
    }
    r.status = sim.status();
    r.message = sim.divergenceMessage();
    if (r.interruptedBy != 0) {
        char buf[96];
        if (r.interruptedBy == StopToken::kCancelled)
            std::snprintf(buf, sizeof buf, "cancelled at t = %g s", sim.time());
        else
            std::snprintf(buf, sizeof buf, "interrupted by %s at t = %g s",
                          signalName(r.interruptedBy), sim.time());
        r.message = buf;
    } else if (r.overLimit) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "stopped at t = %g s: %s of joint %d is at least %g > %g",
                      r.overLimit->time, std::string(r.overLimit->metric).c_str(),
                      r.overLimit->joint + 1, r.overLimit->lowerBound, r.overLimit->limit);
        r.message = buf;
    }
    r.steps = sim.stepCount();
    r.time = sim.time();
    r.joints = sim.metrics().joints();
    char note[160];
    if (r.status == RunStatus::Diverged) {
        std::snprintf(note, sizeof note, "the run diverged at t = %g s", r.time);
        for (JointMetrics& m : r.joints) {
            m.maxErrorAfter.reset();
            m.settlingTime.reset();
            m.steadyRms.reset();
        }
        r.lateNote = r.settleNote = note;
    } else if (!r.joints[0].maxErrorAfter) {
        std::snprintf(note, sizeof note,
                      "no sample at or after loop.settleWindow = %g s (the run ends at t = %g s)",
                      s.loop.settleWindow, r.time);
        r.lateNote = note;
    }
    return r;
}

}  // namespace sa
