#include "io/ScenarioJson.h"

#include <type_traits>

namespace sa::io {

namespace {

template <class Keep>
void writeSectionsIf(JsonWriter& w, const Scenario& s, Keep keep) {
    visitSections([&](auto where) {
        if (!keep(controlSectionOf(where))) return;
        const auto& section = where.in(s);
        using T = std::remove_cvref_t<decltype(section)>;
        w.key(where.name);
        w.beginObject();
        for (const auto& c : T::choices()) {
            w.key(c.name);
            w.value(c.get(section));
        }
        for (const auto& f : T::fields()) {
            w.key(f.info.name);
            if (f.isFlag())
                w.value(f.get(section) != 0.0);
            else
                w.value(f.get(section));
        }
        w.endObject();
    });
}

}  // namespace

void writeSections(JsonWriter& w, const Scenario& s) {
    writeSectionsIf(w, s, [](ControlSections) { return true; });
}

void writeSections(JsonWriter& w, const Scenario& s, ControlSections only) {
    writeSectionsIf(w, s, [only](ControlSections section) { return only.has(section); });
}

}  // namespace sa::io
