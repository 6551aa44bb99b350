#include "io/ExportRecord.h"

#include <algorithm>
#include <cstdio>

#include "control/ControllerRegistry.h"
#include "control/SwitchingFunction.h"
#include "io/JsonWriter.h"
#include "io/ScenarioIo.h"
#include "io/ScenarioJson.h"

namespace sa::io {

namespace {

void timeRange(JsonWriter& w, double t0, double t1) {
    w.key("timeRange");
    w.beginArray();
    w.value(t0);
    w.value(t1);
    w.endArray();
}

void run(JsonWriter& w, const RecordedRun& r) {
    const ControlParams& c = r.scenario.control;
    const ControllerEntry& law = controllerEntry(c.controller.kind);
    w.beginObject();
    w.key("name");
    w.value(r.name);
    w.key("controller");
    w.value(toString(c.controller.kind));
    w.key("switching");
    w.value(toString(c.controller.switching));
    // The gains the law reads (ControllerEntry::sections), as in a scenario file.
    w.key("gains");
    w.beginObject();
    writeSections(w, r.scenario, law.sections);
    w.endObject();
    w.key("scenario");
    w.beginObject();
    w.key("schema");
    w.value(kSchemaVersion);
    writeSections(w, r.scenario);
    w.endObject();
    timeRange(w, r.t0, r.t1);
    w.key("samples");
    w.value(r.samples);
    w.endObject();
}

}  // namespace

QByteArray exportRecordJson(const ExportRecord& r) {
    JsonWriter w;
    w.beginObject();
    w.key("slidingarm");
    w.value(r.version);
    w.key("what");
    w.value(r.what);
    w.key("files");
    w.beginArray();
    for (const std::string& f : r.files) w.value(f);
    w.endArray();
    timeRange(w, r.t0, r.t1);
    w.key("runs");
    w.beginArray();
    for (const RecordedRun& x : r.runs) run(w, x);
    w.endArray();
    w.endObject();
    return w.bytes();
}

QString recordPathFor(const QString& path) {
    return path + QStringLiteral(".json");
}

std::string exportCaption(const ExportRecord& r) {
    std::string laws;
    for (const RecordedRun& x : r.runs) {
        if (!laws.empty()) laws += ", ";
        laws += x.name.empty() ? std::string(toString(x.scenario.control.controller.kind)) : x.name;
        laws += " (" + std::string(toString(x.scenario.control.controller.switching)) + ")";
    }
    char range[64];
    std::snprintf(range, sizeof range, "t %g-%g s", r.t0, r.t1);
    return "slidingarm " + r.version + (laws.empty() ? "" : ", " + laws) + ", " + range;
}

}  // namespace sa::io
