#include "control/ExternalLaws.h"

#include <array>
#include <deque>
#include <mutex>
#include <stdexcept>

#include "control/Controller.h"

namespace sa {

namespace {

struct External {
    std::string name, title;
    std::vector<ExternalGain> gains;
    /// What the entry's tunables point at, one per slot of ControlParams::external: the
    /// address names the law and the slot.
    std::array<char, ExternalGains::kMax> tags{};
    ExternalFactory make;
    ControllerEntry entry;  // its name and title view the strings above
};

// A deque: an entry stays where it is as others are added, so the references
// externalEntry() hands out stay valid.
std::deque<External>& table() {
    static std::deque<External> t;
    return t;
}
std::mutex& tableMutex() {
    static std::mutex m;
    return m;
}

std::size_t firstExternal() {
    return controllers().size();
}

External* find(ControllerKind k) {
    const auto i = static_cast<std::size_t>(k);
    if (i < firstExternal() || i - firstExternal() >= table().size()) return nullptr;
    return &table()[i - firstExternal()];
}

std::unique_ptr<Controller> makeExternal(const ControlParams& p,
                                         std::shared_ptr<const NominalModel>) {
    ExternalFactory make;
    {
        std::lock_guard lock(tableMutex());
        if (External* e = find(p.controller.kind)) make = e->make;
    }
    if (!make) throw std::invalid_argument("an external law that is not registered");
    return make(p);
}

void setTunables(External& e) {
    e.entry.tunable = {};
    for (std::size_t i = 0; i < e.gains.size(); ++i) e.entry.tunable[i].member = &e.tags[i];
}

ExternalGainSlot slotOf(const External& e, std::size_t i) {
    const ExternalGain& g = e.gains[i];
    return {.law = e.entry.kind,
            .lawName = e.name,
            .gainName = g.name,
            .index = i,
            .lo = g.lo,
            .hi = g.hi,
            .value = g.value};
}

}  // namespace

ControllerKind registerExternalLaw(const std::string& name, const std::string& title,
                                   std::vector<ExternalGain> gains, ExternalFactory make) {
    if (name.empty()) throw std::invalid_argument("a law needs a name");
    for (std::string_view n : controllerNames())
        if (n == name)
            throw std::invalid_argument(
                std::string("law ").append(name).append(": a built-in law has that name"));
    if (gains.size() > ExternalGains::kMax)
        throw std::invalid_argument(std::string("law ")
                                        .append(name)
                                        .append(": at most ")
                                        .append(std::to_string(ExternalGains::kMax))
                                        .append(" gains"));
    std::lock_guard lock(tableMutex());
    for (External& e : table())
        if (e.name == name) {
            e.gains = std::move(gains);
            e.make = std::move(make);
            setTunables(e);
            return e.entry.kind;
        }
    External& e = table().emplace_back();
    e.name = name;
    e.title = title.empty() ? name : title;
    e.gains = std::move(gains);
    e.make = std::move(make);
    e.entry =
        ControllerEntry{.kind = static_cast<ControllerKind>(firstExternal() + table().size() - 1),
                        .name = e.name,
                        .title = e.title,
                        .modelFree = true,
                        .make = &makeExternal};
    setTunables(e);
    return e.entry.kind;
}

const ControllerEntry* externalEntry(ControllerKind k) {
    std::lock_guard lock(tableMutex());
    const External* e = find(k);
    return e ? &e->entry : nullptr;
}

const ControllerEntry* findExternal(std::string_view name) {
    std::lock_guard lock(tableMutex());
    for (const External& e : table())
        if (e.name == name) return &e.entry;
    return nullptr;
}

std::optional<ExternalGainSlot> externalGain(const ControlGain& g) {
    std::lock_guard lock(tableMutex());
    for (const External& e : table())
        for (std::size_t i = 0; i < e.gains.size(); ++i)
            if (g.member == &e.tags[i]) return slotOf(e, i);
    return std::nullopt;
}

std::optional<ExternalGainSlot> externalGain(std::string_view path) {
    const std::size_t dot = path.find('.');
    if (dot == std::string_view::npos) return std::nullopt;
    std::lock_guard lock(tableMutex());
    for (const External& e : table()) {
        if (e.name != path.substr(0, dot)) continue;
        for (std::size_t i = 0; i < e.gains.size(); ++i)
            if (e.gains[i].name == path.substr(dot + 1)) return slotOf(e, i);
    }
    return std::nullopt;
}

bool isExternal(ControllerKind k) {
    return externalEntry(k) != nullptr;
}

}  // namespace sa
