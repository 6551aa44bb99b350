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

// True when some field or choice of T waits for the next reset.
template <class T>
bool waitsForReset() {
    for (const auto& f : T::fields())
        if (f.info.needsReset) return true;
    for (const auto& c : T::choices())
        if (c.needsReset) return true;
    return false;
}

}  // namespace

void takeLiveSettings(Scenario& running, const Scenario& posted) {
    // Section by section, each held by its member path (the tables decide what waits);
    // the plant and the initial state are built only at a reset.
    visitSections([&](auto section) {
        auto& to = section.in(running);
        const auto& from = section.in(posted);
        using T = std::remove_cvref_t<decltype(to)>;
        if constexpr (!std::is_same_v<T, PlantParams> && !std::is_same_v<T, InitialState>) {
            if (!waitsForReset<T>()) {
                to = from;
                return;
            }
            T next = from;
            keepResetOnly(to, next);
            to = next;
        }
    });
}

Scenario liveSettings(const Scenario& running, const Scenario& posted) {
    Scenario next = running;
    takeLiveSettings(next, posted);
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
