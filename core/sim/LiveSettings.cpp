#include "sim/LiveSettings.h"

#include <type_traits>

namespace sa {

namespace {

// Copies the fields of `from` whose table marks them needsReset into `to`.
template <class T>
void keepResetOnly(const T& from, T& to) {
    for (const auto& f : T::fields())
        if (f.info.needsReset) f.set(to, f.get(from));
    for (const auto& c : T::choices())
        if (c.needsReset) c.set(to, c.get(from));
}

// keepResetOnly over every section, matched by name (the tables decide what waits).
void keepResetOnly(const Scenario& from, Scenario& to) {
    forEachSection(to, [&](std::string_view name, auto& toSection) {
        using T = std::remove_cvref_t<decltype(toSection)>;
        forEachSection(from, [&](std::string_view fromName, const auto& fromSection) {
            if constexpr (std::is_same_v<T, std::remove_cvref_t<decltype(fromSection)>>) {
                if (fromName == name) keepResetOnly(fromSection, toSection);
            }
        });
    });
}

}  // namespace

Scenario liveSettings(const Scenario& running, const Scenario& posted) {
    Scenario next = posted;
    keepResetOnly(running, next);
    next.plant = running.plant;
    next.initial = running.initial;
    return next;
}

bool actsLive(const ScenarioField& field) {
    // Asked of liveSettings itself, so the answer cannot drift from what a run does.
    const Scenario running;
    Scenario posted = running;
    const double now = field.get(running);
    field.set(posted, now == 0.0 ? 1.0 : 0.0);  // another value, a flag's other state too
    return field.get(liveSettings(running, posted)) != now;
}

}  // namespace sa
