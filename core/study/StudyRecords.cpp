#include "study/StudyRecords.h"

#include <charconv>
#include <cmath>

#include "params/Number.h"

namespace sa {

namespace {

constexpr std::string_view kSearchHeader =
    "task,kind,controller,seed,chatteringLimit,objective,budgetMet,evaluations,cap,converged,"
    "overBudget,refused,diverged,gains";
constexpr std::string_view kScenarioHeader =
    "task,set,scenario,diverged,objective,steadyRms1,steadyRms2,rms1,rms2,settling1,settling2,"
    "chattering,maxTorque,budgetHeld";

void put(std::string& out, double v) {
    appendNumber(out, v, NumberForm::Shortest);
}
void put(std::string& out, std::size_t v) {
    out += std::to_string(v);
}
void put(std::string& out, bool v) {
    out += v ? "yes" : "no";
}
void put(std::string& out, std::string_view v) {
    out += v;
}

template <class... T>
void row(std::string& out, const T&... cells) {
    bool first = true;
    ((out += first ? "" : ",", first = false, put(out, cells)), ...);
    out += '\n';
}

std::vector<std::string_view> cells(std::string_view line, char sep) {
    std::vector<std::string_view> out;
    while (true) {
        const std::size_t at = line.find(sep);
        out.push_back(line.substr(0, at));
        if (at == std::string_view::npos) return out;
        line.remove_prefix(at + 1);
    }
}

/// Reads the cells of one row in order; the first wrong cell is kept as the failure.
class Reader {
  public:
    explicit Reader(std::vector<std::string_view> cells) : cells_(std::move(cells)) {}
    double number() {
        const std::string_view c = next();
        double v = 0.0;
        const auto [end, ec] = std::from_chars(c.data(), c.data() + c.size(), v);
        if (ec != std::errc() || end != c.data() + c.size()) fail(c, "is no number");
        return v;
    }
    std::uint64_t whole() {
        const std::string_view c = next();
        std::uint64_t v = 0;
        const auto [end, ec] = std::from_chars(c.data(), c.data() + c.size(), v);
        if (ec != std::errc() || end != c.data() + c.size()) fail(c, "is no whole number");
        return v;
    }
    bool yesNo() {
        const std::string_view c = next();
        if (c != "yes" && c != "no") fail(c, "is neither yes nor no");
        return c == "yes";
    }
    std::string_view text() { return next(); }
    void fail(std::string_view cell, std::string_view why) {
        if (error_.empty()) error_ = std::string("'").append(cell).append("' ").append(why);
    }
    [[nodiscard]] const std::string& error() const { return error_; }

  private:
    std::string_view next() {
        if (at_ < cells_.size()) return cells_[at_++];
        fail("", "missing");
        return {};
    }
    std::vector<std::string_view> cells_;
    std::size_t at_ = 0;
    std::string error_;
};

template <class Row, class Read>
std::optional<std::vector<Row>> parseRows(std::string_view text, std::string_view header,
                                          std::size_t columns, std::string* error, Read read) {
    std::vector<Row> rows;
    std::size_t lineNo = 0;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        const std::string_view line = text.substr(0, end);
        text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
        ++lineNo;
        const auto fail = [&](const std::string& why) {
            if (error)
                *error =
                    std::string("line ").append(std::to_string(lineNo)).append(": ").append(why);
            return std::nullopt;
        };
        if (lineNo == 1) {
            if (line != header)
                return fail(std::string("the header is not '").append(header).append("'"));
            continue;
        }
        std::vector<std::string_view> c = cells(line, ',');
        if (c.size() != columns)
            return fail(std::to_string(c.size()) + " cells, not " + std::to_string(columns));
        Reader r(std::move(c));
        Row out;
        read(r, out);
        if (!r.error().empty()) return fail(r.error());
        rows.push_back(std::move(out));
    }
    if (lineNo == 0) {
        if (error) *error = "line 1: empty, no header";
        return std::nullopt;
    }
    return rows;
}

}  // namespace

std::string_view toString(SearchKind k) {
    return k == SearchKind::Seed ? "seed" : "front";
}
std::string_view toString(StudySet s) {
    return s == StudySet::Validation ? "validation" : "stress";
}

std::string searchesCsv(const std::vector<SearchRecord>& rows) {
    std::string out(kSearchHeader);
    out += '\n';
    for (const SearchRecord& r : rows) {
        std::string gains;
        for (std::size_t i = 0; i < r.gains.size(); ++i) {
            if (i > 0) gains += ';';
            put(gains, r.gains[i]);
        }
        row(out, r.task, toString(r.kind), toString(r.law), std::to_string(r.seed),
            r.chatteringLimit, r.objective, r.budgetMet, r.evaluations, r.cap, r.converged,
            r.overBudget, r.refused, r.diverged, std::string_view(gains));
    }
    return out;
}

std::string scenariosCsv(const std::vector<ScenarioRecord>& rows) {
    std::string out(kScenarioHeader);
    out += '\n';
    for (const ScenarioRecord& r : rows)
        row(out, r.task, toString(r.set), r.scenario, r.diverged, r.objective, r.steadyRms[0],
            r.steadyRms[1], r.rms[0], r.rms[1], r.settling[0], r.settling[1], r.chattering,
            r.maxTorque, r.budgetHeld);
    return out;
}

std::optional<std::vector<SearchRecord>> parseSearchesCsv(std::string_view text,
                                                          std::string* error) {
    return parseRows<SearchRecord>(text, kSearchHeader, 14, error, [](Reader& r, SearchRecord& s) {
        s.task = r.whole();
        const std::string_view kind = r.text();
        if (kind == "seed" || kind == "front")
            s.kind = kind == "seed" ? SearchKind::Seed : SearchKind::Front;
        else
            r.fail(kind, "is neither seed nor front");
        const std::string_view law = r.text();
        if (const ControllerEntry* e = findController(law))
            s.law = e->kind;
        else
            r.fail(law, "is no controller");
        s.seed = r.whole();
        s.chatteringLimit = r.number();
        s.objective = r.number();
        s.budgetMet = r.yesNo();
        s.evaluations = r.whole();
        s.cap = r.whole();
        s.converged = r.yesNo();
        s.overBudget = r.whole();
        s.refused = r.whole();
        s.diverged = r.whole();
        const std::string_view gains = r.text();
        if (!gains.empty())
            for (std::string_view g : cells(gains, ';')) {
                Reader one({g});
                s.gains.push_back(one.number());
                if (!one.error().empty()) r.fail(g, "is no gain");
            }
    });
}

std::optional<std::vector<ScenarioRecord>> parseScenariosCsv(std::string_view text,
                                                             std::string* error) {
    return parseRows<ScenarioRecord>(
        text, kScenarioHeader, 14, error, [](Reader& r, ScenarioRecord& s) {
            s.task = r.whole();
            const std::string_view set = r.text();
            if (set == "validation" || set == "stress")
                s.set = set == "validation" ? StudySet::Validation : StudySet::Stress;
            else
                r.fail(set, "is neither validation nor stress");
            s.scenario = r.whole();
            s.diverged = r.yesNo();
            s.objective = r.number();
            s.steadyRms = {r.number(), r.number()};
            s.rms = {r.number(), r.number()};
            s.settling = {r.number(), r.number()};
            s.chattering = r.number();
            s.maxTorque = r.number();
            s.budgetHeld = r.yesNo();
        });
}

}  // namespace sa
