#include "io/ScenarioSchema.h"

#include <cmath>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "control/ControllerRegistry.h"
#include "io/JsonWriter.h"
#include "io/ScenarioIo.h"

namespace sa::io {

namespace {

std::string fieldDescription(const ParamInfo& info) {
    std::string d(info.doc);
    if (!info.symbol.empty() || !info.unit.empty()) {
        d += " [";
        d += info.symbol;
        if (!info.symbol.empty() && !info.unit.empty()) d += ", ";
        d += info.unit;
        d += "]";
    }
    return d;
}

// The laws that read a section, when not every law does: a gain section's laws, or for
// the fuzzy model's section the laws that run on that model.
template <class T, class S>
std::vector<std::string_view> readers(S section) {
    std::vector<std::string_view> names;
    for (const ControllerEntry& law : controllers()) {
        const ControlSections own = controlSectionOf(section);
        const bool reads = std::is_same_v<T, FuzzyModelParams>
                               ? law.fuzzyModel
                               : !isGainSection(own) || law.reads(own);
        if (reads) names.push_back(law.name);
    }
    if (names.size() == controllers().size()) names.clear();
    return names;
}

// "the control law: nftsmc-t2 — its title; ..." for the choice whose options are the laws.
std::string choiceDescription(std::string_view doc, std::span<const std::string_view> options) {
    std::string d(doc);
    if (options.data() != controllerNames().data()) return d;
    for (const ControllerEntry& law : controllers()) {
        d += &law == controllers().data() ? ": " : "; ";
        d += law.name;
        d += " — ";
        d += law.title;
    }
    return d;
}

template <class S, class T>
void writeSectionSchema(JsonWriter& w, const S& section, const T& defaults) {
    w.beginObject();
    w.key("title");
    w.value(section.title);
    if (const auto names = readers<T>(section); !names.empty()) {
        w.key("description");
        w.value("read only by " + joinOptions(names));
    }
    w.key("type");
    w.value("object");
    w.key("additionalProperties");
    w.value(false);
    w.key("properties");
    w.beginObject();
    for (const auto& c : T::choices()) {
        w.key(c.name);
        w.beginObject();
        w.key("description");
        w.value(choiceDescription(c.doc, c.options));
        w.key("enum");
        w.beginArray();
        for (const auto& o : c.options) w.value(o);
        w.endArray();
        w.key("default");
        w.value(c.get(defaults));
        w.endObject();
    }
    for (const auto& f : T::fields()) {
        const ParamInfo& info = f.info;
        w.key(info.name);
        w.beginObject();
        w.key("description");
        w.value(fieldDescription(info));
        w.key("type");
        if (f.isFlag()) {
            w.value("boolean");
            w.key("default");
            w.value(f.get(defaults) != 0.0);
            w.endObject();
            continue;
        }
        w.value(info.integer ? "integer" : "number");
        if (std::isfinite(info.range.min)) {
            w.key(info.range.minOpen ? "exclusiveMinimum" : "minimum");
            w.value(info.range.min);
        }
        if (std::isfinite(info.range.max)) {
            w.key(info.range.maxOpen ? "exclusiveMaximum" : "maximum");
            w.value(info.range.max);
        }
        w.key("default");
        w.value(f.get(defaults));
        w.endObject();
    }
    w.endObject();
    w.endObject();
}

}  // namespace

QByteArray scenarioSchema() {
    JsonWriter w;
    w.beginObject();
    w.key("$schema");
    w.value("https://json-schema.org/draft/2020-12/schema");
    w.key("title");
    w.value("slidingarm scenario");
    w.key("description");
    w.value(
        "One run of the two-link arm. Every field has a default, so {} is valid. Generated "
        "by `slidingarm schema` from the parameter tables. Readers also refuse files larger "
        "than " +
        std::to_string(kMaxScenarioBytes) +
        " bytes and apply cross-field rules the schema cannot express (e.g. nftsmc.alpha > "
        "nftsmc.beta).");
    w.key("type");
    w.value("object");
    w.key("additionalProperties");
    w.value(false);
    w.key("properties");
    w.beginObject();
    w.key("schema");
    w.beginObject();
    w.key("description");
    w.value("format version");
    w.key("const");
    w.value(kSchemaVersion);
    w.endObject();
    w.key("description");
    w.beginObject();
    w.key("description");
    w.value("one line saying what the scenario shows");
    w.key("type");
    w.value("string");
    w.endObject();
    const Scenario defaults;
    visitSections([&](auto section) {
        w.key(section.name);
        writeSectionSchema(w, section, section.in(defaults));
    });
    w.endObject();
    w.endObject();
    return w.bytes();
}

}  // namespace sa::io
