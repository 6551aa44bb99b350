#include "sim/FieldPath.h"

#include <type_traits>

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

}  // namespace

std::optional<ScenarioField> scenarioField(const ControlGain& g) {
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
