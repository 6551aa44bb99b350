#include "sim/FieldPath.h"

#include <type_traits>

#include "control/ExternalLaws.h"

namespace sa {

namespace {

std::string joined(std::string_view section, std::string_view name) {
    std::string p(section);
    p += '.';
    p += name;
    return p;
}

// The numeric field f of the section `section`, with its path.
template <class S, class T>
ScenarioField fieldOf(S section, const Field<T>& f) {
    return ScenarioField{.path = joined(section.name, f.info.name),
                         .info = f.info,
                         .flag = f.isFlag(),
                         .get = [f](const Scenario& s) { return f.get(S::in(s)); },
                         .set = [f](Scenario& s, double v) { f.set(S::in(s), v); }};
}

// The gain of a law registered at run time: in a scenario that runs another law it reads
// as the value the registration gives it, as a built-in gain reads as its default.
ScenarioField externalField(const ExternalGainSlot& g) {
    ParamInfo info{.name = g.gainName, .range = {.min = g.lo, .max = g.hi}};
    return ScenarioField{
        .path = joined(g.lawName, g.gainName),
        .info = info,
        .get =
            [g](const Scenario& s) {
                return s.control.controller.kind == g.law ? s.control.external.values[g.index]
                                                          : g.value;
            },
        .set = [g](Scenario& s, double v) { s.control.external.values[g.index] = v; }};
}

}  // namespace

std::optional<ScenarioField> scenarioField(const ControlGain& g) {
    if (const auto slot = externalGain(g)) return externalField(*slot);
    std::optional<ScenarioField> found;
    visitSections([&](auto section) {
        if (controlSectionOf(section) != g.section) return;
        using T = std::remove_cvref_t<decltype(section.in(std::declval<Scenario&>()))>;
        for (const Field<T>& f : T::fields())
            if (f.member == g.member) found = fieldOf(section, f);
    });
    return found;
}

std::optional<ScenarioField> findScenarioField(std::string_view path, FieldLookup* kind) {
    std::optional<ScenarioField> found;
    FieldLookup what = FieldLookup::Unknown;
    visitSections([&](auto section) {
        using T = std::remove_cvref_t<decltype(section.in(std::declval<Scenario&>()))>;
        for (const Field<T>& f : T::fields()) {
            if (found || joined(section.name, f.info.name) != path) continue;
            what = FieldLookup::Numeric;
            found = fieldOf(section, f);
        }
        for (const ChoiceField<T>& c : T::choices())
            if (joined(section.name, c.name) == path) what = FieldLookup::Choice;
    });
    if (!found)
        if (const auto slot = externalGain(path)) {
            what = FieldLookup::Numeric;
            found = externalField(*slot);
        }
    if (kind) *kind = what;
    return found;
}

std::vector<std::string> scenarioFieldPaths() {
    std::vector<std::string> paths;
    visitSections([&](auto section) {
        using T = std::remove_cvref_t<decltype(section.in(std::declval<Scenario&>()))>;
        for (const Field<T>& f : T::fields())
            if (!f.isFlag()) paths.push_back(joined(section.name, f.info.name));
    });
    return paths;
}

}  // namespace sa
