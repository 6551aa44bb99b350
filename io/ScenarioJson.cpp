#include "io/ScenarioJson.h"

namespace sa::io {

void writeSections(JsonWriter& w, const Scenario& s) {
    forEachSection(s, [&w](std::string_view name, const auto& section) {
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

}  // namespace sa::io
