#include "runs/RunRecord.h"

#include "runs/RunList.h"

#ifndef SLIDINGARM_VERSION
#define SLIDINGARM_VERSION "unknown"
#endif

namespace sa::ui {

namespace {

io::RecordedRun recorded(const RunView& r) {
    io::RecordedRun out;
    out.name = r.name.toStdString();
    out.scenario = r.applied;
    const auto& s = r.history.samples();
    out.samples = long(s.size());
    if (!s.empty()) out.t0 = s.front().t, out.t1 = s.back().t;
    return out;
}

}  // namespace

bool exported(const RunList& runs, const RunView& r) {
    return r.visible || runs.size() == 1;
}

io::ExportRecord recordRuns(const RunList& runs, std::string what, double t0, double t1, bool all) {
    io::ExportRecord out;
    out.what = std::move(what);
    out.version = SLIDINGARM_VERSION;
    out.t0 = t0;
    out.t1 = t1;
    for (const RunView& r : runs.runs())
        if (all || exported(runs, r)) out.runs.push_back(recorded(r));
    return out;
}

io::ExportRecord recordRun(const RunView& run, std::string what) {
    io::ExportRecord out;
    out.what = std::move(what);
    out.version = SLIDINGARM_VERSION;
    out.runs.push_back(recorded(run));
    out.t0 = out.runs.front().t0;
    out.t1 = out.runs.front().t1;
    return out;
}

}  // namespace sa::ui
