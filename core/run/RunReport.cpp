#include "run/RunReport.h"

namespace sa {

const char* statusName(const RunResult& r) {
    switch (r.status) {
        case RunStatus::Finished:
            return "finished";
        case RunStatus::Diverged:
            return "diverged";
        case RunStatus::Running:
            break;
    }
    if (r.interruptedBy != 0) return "partial";
    return r.overLimit ? "stopped" : "running";
}

std::string runNote(const RunResult& r) {
    if (r.settleNote.empty() || r.settleNote == r.lateNote) return r.lateNote;
    if (r.lateNote.empty()) return r.settleNote;
    return r.lateNote + "; " + r.settleNote;
}

}  // namespace sa
