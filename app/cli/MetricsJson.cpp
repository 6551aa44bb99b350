#include "cli/MetricsJson.h"

#include "io/JsonWriter.h"
#include "io/ScenarioIo.h"
#include "io/ScenarioJson.h"

namespace sa::cli {

const char* statusName(RunStatus s) {
    switch (s) {
        case RunStatus::Finished:
            return "finished";
        case RunStatus::Diverged:
            return "diverged";
        case RunStatus::Running:
            break;
    }
    return "running";
}

const char* statusName(const RunResult& r) {
    return r.interruptedBy != 0 && r.status == RunStatus::Running ? "partial"
                                                                  : statusName(r.status);
}

QByteArray metricsJson(const RunResult& r, const QString& origin, const QString& description) {
    io::JsonWriter w;
    w.beginObject();
    w.key("slidingarm");
    w.value(SLIDINGARM_VERSION);
    w.key("source");
    w.value(origin.toStdString());
    w.key("status");
    w.value(statusName(r));
    w.key("message");
    w.value(r.message);
    w.key("controller");
    w.value(toString(r.scenario.control.controller.kind));
    w.key("plant");
    w.value(toString(r.scenario.plant.kind));
    w.key("steps");
    w.value(r.steps);
    w.key("totalSteps");
    w.value(r.totalSteps);
    w.key("time");
    w.value(r.time);
    if (!r.durationNote.empty()) {
        w.key("durationNote");
        w.value(r.durationNote);
    }
    w.key("units");
    w.beginObject();
    for (const auto& [k, u] : {std::pair{"rmsError", "rad"},
                               {"maxErrorAfter", "rad"},
                               {"settlingTime", "s"},
                               {"torqueEnergy", "N^2 m^2 s"},
                               {"chattering", "N m/s"},
                               {"maxTorque", "N m"},
                               {"iae", "rad s"},
                               {"itae", "rad s^2"},
                               {"steadyRms", "rad"}}) {
        w.key(k);
        w.value(u);
    }
    w.endObject();
    w.key("joints");
    w.beginArray();
    for (int j = 0; j < 2; ++j) {
        const JointMetrics& m = r.joints[j];
        w.beginObject();
        w.key("joint");
        w.value(j + 1);
        w.key("rmsError");
        w.value(m.rmsError);
        // null with the reason, never a 0 that would read as perfect tracking
        w.key("maxErrorAfter");
        m.maxErrorAfter ? w.value(*m.maxErrorAfter) : w.null();
        if (!m.maxErrorAfter) {
            w.key("maxErrorAfterNote");
            w.value(r.lateNote);
        }
        w.key("settlingTime");
        m.settlingTime ? w.value(*m.settlingTime) : w.null();
        if (!m.settlingTime) {
            w.key("settlingTimeNote");
            w.value(r.settleNote);
        }
        w.key("torqueEnergy");
        w.value(m.torqueEnergy);
        w.key("chattering");
        w.value(m.chattering);
        w.key("maxTorque");
        w.value(m.maxTorque);
        w.key("iae");
        w.value(m.iae);
        w.key("itae");
        w.value(m.itae);
        // After the earlier keys, so that they read as they always did; null as max|e| late.
        w.key("steadyRms");
        m.steadyRms ? w.value(*m.steadyRms) : w.null();
        w.endObject();
    }
    w.endArray();
    w.key("finiteTimeBound");
    w.beginObject();
    w.key("about");
    w.value(
        "reaching-time bound of the nftsmc surface from the initial error, eqs. (21)-(23); "
        "tc is null when the bound does not exist");
    w.key("joints");
    w.beginArray();
    for (int j = 0; j < 2; ++j) {
        const FiniteTimeBound& b = r.bounds[j];
        w.beginObject();
        w.key("joint");
        w.value(j + 1);
        w.key("finite");
        w.value(b.finite);
        w.key("tc");
        w.value(b.tc);  // infinity is written as null
        w.key("beta1");
        w.value(b.beta1);
        w.key("beta2");
        w.value(b.beta2);
        w.key("V0");
        w.value(b.v0);
        w.key("note");
        w.value(b.note);
        w.endObject();
    }
    w.endArray();
    w.endObject();
    w.key("scenario");
    w.beginObject();
    w.key("schema");
    w.value(io::kSchemaVersion);
    if (!description.isEmpty()) {
        w.key("description");
        w.value(description.toStdString());
    }
    io::writeSections(w, r.scenario);
    w.endObject();
    w.endObject();
    return w.bytes();
}

}  // namespace sa::cli
