#include "tune/ScenarioSet.h"

#include "params/Number.h"
#include "sim/FieldValue.h"
#include "tune/SearchBox.h"

namespace sa {

namespace {

constexpr std::size_t kMaxPoints = 10000;

std::vector<std::string_view> split(std::string_view s, char sep) {
    std::vector<std::string_view> parts;
    while (true) {
        const std::size_t at = s.find(sep);
        std::string_view part = s.substr(0, at);
        while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
        while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
        parts.push_back(part);
        if (at == std::string_view::npos) return parts;
        s.remove_prefix(at + 1);
    }
}

struct Factor {
    ScenarioField field;
    std::vector<double> values;
};

}  // namespace

std::string SetPoint::label() const {
    std::string out;
    for (const auto& [f, v] : changes) {
        if (!out.empty()) out += ' ';
        out += f.path;
        out += '=';
        out += number(v);
    }
    return out.empty() ? "the scenario" : out;
}

Scenario SetPoint::applied(const Scenario& base) const {
    Scenario s = base;
    for (const auto& [f, v] : changes) f.set(s, v);
    return s;
}

std::optional<std::vector<SetPoint>> parseScenarioSet(std::string_view text, std::string* error) {
    const auto fail = [&](std::string_view part, const std::string& why) {
        if (error) {
            error->assign(1, '\'');
            error->append(part);
            error->append("': ");
            error->append(why);
        }
        return std::nullopt;
    };
    std::vector<SetPoint> points;
    for (std::string_view group : split(text, '+')) {
        if (group.empty()) return fail(text, "an empty group (between two '+' or at an end)");
        std::vector<Factor> factors;
        FieldsNamed named;
        std::size_t count = 1;
        for (std::string_view factor : split(group, ';')) {
            const std::size_t eq = factor.find('=');
            if (eq == std::string_view::npos) return fail(factor, "must read FIELD=V[,V...]");
            std::string_view path = factor.substr(0, eq);
            while (!path.empty() && path.back() == ' ') path.remove_suffix(1);
            FieldLookup kind{};
            auto field = findScenarioField(path, &kind);
            if (!field || field->flag) {
                std::string why = kind == FieldLookup::Choice || field ? "'" : "unknown field '";
                why += path;
                why += kind == FieldLookup::Choice || field ? "' is not a numeric field" : "'";
                return fail(factor, why);
            }
            if (!named.add(field->path))
                return fail(group, "names " + field->path + " twice; which value counts?");
            Factor f{.field = *field, .values = {}};
            for (std::string_view v : split(factor.substr(eq + 1), ',')) {
                std::string why;
                const std::optional<double> x = parseFieldValue(*field, v, &why);
                if (!x) return fail(factor, why);
                f.values.push_back(*x);
            }
            count *= f.values.size();
            if (count > kMaxPoints) return fail(group, "more than 10000 scenarios");
            factors.push_back(std::move(f));
        }
        for (std::size_t i = 0; i < count; ++i) {
            SetPoint p;
            std::size_t rest = i;
            for (std::size_t k = factors.size(); k-- > 0;) {
                const Factor& f = factors[k];
                p.changes.insert(p.changes.begin(), {f.field, f.values[rest % f.values.size()]});
                rest /= f.values.size();
            }
            points.push_back(std::move(p));
        }
        if (points.size() > kMaxPoints) return fail(text, "more than 10000 scenarios");
    }
    return points;
}

std::optional<std::vector<Scenario>> readScenarioSet(std::string_view text, const Scenario& base,
                                                     std::span<const ControllerKind> kinds,
                                                     std::string* error,
                                                     std::vector<SetPoint>* points) {
    std::optional<std::vector<SetPoint>> set = parseScenarioSet(text, error);
    if (!set) return std::nullopt;
    for (const SetPoint& point : *set)
        for (const auto& [field, value] : point.changes)
            for (const ControllerKind k : kinds)
                for (const TunedGain& g : searchBox(k))
                    if (g.field.path == field.path) {
                        *error = field.path + " is a gain the tuning searches for " +
                                 std::string(toString(k)) + "; a set cannot change it";
                        return std::nullopt;
                    }
    std::vector<Scenario> scenarios;
    for (const SetPoint& point : *set) {
        scenarios.push_back(point.applied(base));
        try {
            validate(scenarios.back());
        } catch (const ValidationError& e) {
            *error = point.label() + " is refused: " + e.what();
            return std::nullopt;
        }
    }
    if (points) *points = std::move(*set);
    return scenarios;
}

}  // namespace sa
