#include "sim/ScenarioDifference.h"

#include <charconv>
#include <cstdio>
#include <type_traits>

#include "control/ControllerRegistry.h"

namespace sa {

namespace {

// The shortest decimal that reads back to exactly v: two runs never look alike by rounding.
std::string number(double v) {
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    return ec == std::errc{} ? std::string(buf, end) : std::string("?");
}

// Four significant digits, minus as "−": for a person, who reads the first few.
std::string rounded(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    std::string out(buf);
    if (!out.empty() && out.front() == '-') out.replace(0, 1, "\u2212");
    return out;
}

template <class T>
bool usesField(const T& s, std::string_view name) {
    if constexpr (requires { s.uses(name); })
        return s.uses(name);
    else
        return true;
}

// Sections that hold the law's own settings (those of ControlParams): named without their
// section.
template <class S>
bool isControlSection(S section) {
    return !controlSectionOf(section).empty();
}

// True when the section has an effect on the law.
template <class S>
bool matters(const ControllerEntry& law, S section) {
    using T = std::remove_cvref_t<decltype(S::in(std::declval<const Scenario&>()))>;
    if constexpr (std::is_same_v<T, FuzzyModelParams>) return law.fuzzyModel;
    const ControlSections own = controlSectionOf(section);
    return !isGainSection(own) || law.reads(own);
}

// Appends ", label = value" for every field of the section that differs.
template <class S, class T>
void appendChanges(std::string& out, S section, const T& base, const T& run, Wording wording) {
    const auto label = [&](std::string_view name) {
        return isControlSection(section) ? std::string(name) : qualified(section.name, name);
    };
    for (const Field<T>& f : T::fields()) {
        const double a = f.get(base), b = f.get(run);
        if (a == b || !usesField(run, f.info.name)) continue;
        const ParamInfo& in = f.info;
        if (wording == Wording::Keys) {
            out += ", " + label(in.name) + " = ";
            out += f.isFlag() ? (b != 0.0 ? "on" : "off") : number(b);
        } else if (f.isFlag()) {
            out.append(", ").append(in.label.empty() ? in.name : in.label);
            out.append(b != 0.0 ? " on" : " off");
        } else {
            const std::string_view said = !in.symbol.empty()  ? in.symbol
                                          : !in.label.empty() ? in.label
                                                              : in.name;
            out.append(", ").append(said).append(" = ").append(rounded(b));
            if (!in.unit.empty()) out.append(" ").append(in.unit);
        }
    }
    for (const ChoiceField<T>& c : T::choices()) {
        if constexpr (std::is_same_v<T, ControllerChoice>)
            if (c.name == "kind") continue;  // named first
        const std::string_view a = c.get(base), b = c.get(run);
        if (a == b || !usesField(run, c.name)) continue;
        out.append(", ")
            .append(wording == Wording::Keys ? label(c.name) : std::string(c.name))
            .append(" = ")
            .append(b);
    }
}

}  // namespace

std::string describeDifference(const Scenario& base, const Scenario& run) {
    return describeDifference(base, run, Wording::Keys);
}

std::string describeDifference(const Scenario& base, const Scenario& run, Wording wording) {
    const ControllerEntry& law = controllerEntry(run.control.controller.kind);
    std::string out(law.name);
    for (const bool controlPass : {true, false}) {
        visitSections([&](auto section) {
            if (isControlSection(section) != controlPass || !matters(law, section)) return;
            appendChanges(out, section, section.in(base), section.in(run), wording);
        });
    }
    return out;
}

std::string describeChange(const Scenario& before, const Scenario& after, Wording wording) {
    const std::string all = describeDifference(before, after, wording);
    const std::string_view law = controllerEntry(after.control.controller.kind).name;
    std::string rest = all.size() > law.size() ? all.substr(law.size() + 2) : std::string();
    if (before.control.controller.kind == after.control.controller.kind) return rest;
    return "controller = " + std::string(law) + (rest.empty() ? "" : ", " + rest);
}

}  // namespace sa
