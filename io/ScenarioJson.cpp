#include "io/ScenarioJson.h"

#include <algorithm>

namespace sa::io {

namespace {

template <class Keep>
void writeSectionsIf(JsonWriter& w, const Scenario& s, Keep keep) {
    forEachSection(s, [&w, &keep](std::string_view name, const auto& section) {
        if (!keep(name)) return;
        using T = std::remove_cvref_t<decltype(section)>;
        w.key(name);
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
    writeSectionsIf(w, s, [](std::string_view) { return true; });
}

void writeSections(JsonWriter& w, const Scenario& s, std::span<const std::string_view> only) {
    writeSectionsIf(w, s, [only](std::string_view name) {
        return std::find(only.begin(), only.end(), name) != only.end();
    });
}

}  // namespace sa::io
