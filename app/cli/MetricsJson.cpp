#include "cli/MetricsJson.h"

#include <optional>
#include <string>

#include "io/JsonWriter.h"
#include "io/ScenarioIo.h"
#include "io/ScenarioJson.h"
#include "run/RunReport.h"

namespace sa::cli {

namespace {

constexpr const char* kItaeUnit = "rad·s²";

// Why the run has no value of the figure m, where it says (max |e| late, settling time).
const std::string* missingNote(const MetricInfo& m, const RunResult& r) {
    if (m.name == "maxErrorAfter") return &r.lateNote;
    if (m.name == "settlingTime") return &r.settleNote;
    return nullptr;
}

}  // namespace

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
    // The figures of metricTable(), in its order and with its units, then itae (a
    // figure of the tuner's objective only).
    w.key("units");
    w.beginObject();
    for (const MetricInfo& m : metricTable()) {
        w.key(m.name);
        w.value(m.unit);
    }
    w.key("itae");
    w.value(kItaeUnit);
    w.endObject();
    w.key("joints");
    w.beginArray();
    for (int j = 0; j < 2; ++j) {
        const JointMetrics& joint = r.joints[j];
        w.beginObject();
        w.key("joint");
        w.value(j + 1);
        for (const MetricInfo& m : metricTable()) {
            // null with the reason, never a 0 that would read as perfect tracking
            const std::optional<double> v = m.get(joint);
            w.key(m.name);
            v ? w.value(*v) : w.null();
            if (const std::string* why = v ? nullptr : missingNote(m, r)) {
                w.key(std::string(m.name) + "Note");
                w.value(*why);
            }
        }
        w.key("itae");
        w.value(joint.itae);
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
