#include "control/ControllerRegistry.h"

#include <stdexcept>
#include <string>

#include "control/ComputedTorque.h"
#include "control/Controller.h"
#include "control/Fsmc.h"
#include "control/Nftsmc.h"
#include "control/Ntsmc.h"
#include "control/Smc.h"
#include "control/Tsmc.h"

namespace sa {

namespace {

/// The factory of a law whose constructor takes (args..., params, model).
template <class Law, auto... Args>
std::unique_ptr<Controller> make(const ControlParams& p, std::shared_ptr<const NominalModel> m) {
    return std::make_unique<Law>(Args..., p, std::move(m));
}

using K = ControllerKind;

// The registry: one entry per law, in the order the comparison lists them and the enum
// declares them. Kind, name, title, fuzzy model, gain sections read, factory.
constexpr std::array kControllers{
    ControllerEntry{K::NftsmcT2,
                    "nftsmc-t2",
                    "Nonsingular fast terminal SMC, type-2 fuzzy model",
                    true,
                    {"reaching", "nftsmc"},
                    &make<Nftsmc, K::NftsmcT2>},
    ControllerEntry{K::Nftsmc,
                    "nftsmc",
                    "Nonsingular fast terminal SMC, exact model",
                    false,
                    {"reaching", "nftsmc"},
                    &make<Nftsmc, K::Nftsmc>},
    ControllerEntry{K::Fsmc,
                    "fsmc",
                    "Fuzzy SMC, linear surface (Hamzaoui et al. 2004)",
                    false,
                    {"reaching", "linear"},
                    &make<Fsmc>},
    ControllerEntry{K::Tsmc, "tsmc", "Terminal SMC", false, {"reaching", "tsmc"}, &make<Tsmc>},
    ControllerEntry{K::Ntsmc,
                    "ntsmc",
                    "Nonsingular terminal SMC (Feng, Yu, Man 2002)",
                    false,
                    {"reaching", "ntsmc"},
                    &make<Ntsmc>},
    ControllerEntry{K::Smc,
                    "smc",
                    "Classic SMC with a boundary layer (Slotine & Li)",
                    false,
                    {"reaching", "linear"},
                    &make<Smc>},
    ControllerEntry{
        K::Ctc, "ctc", "Computed torque with a PD loop", false, {"ctc"}, &make<ComputedTorque>},
};

// Entry i is the enumerator of value i, so a kind finds its entry without a search.
constexpr bool inEnumOrder() {
    for (std::size_t i = 0; i < kControllers.size(); ++i)
        if (static_cast<std::size_t>(kControllers[i].kind) != i) return false;
    return true;
}
static_assert(inEnumOrder(), "kControllers must list the laws in ControllerKind's order");

template <class T, class Get>
constexpr std::array<T, kControllers.size()> column(Get get) {
    std::array<T, kControllers.size()> out{};
    for (std::size_t i = 0; i < kControllers.size(); ++i) out[i] = get(kControllers[i]);
    return out;
}
constexpr auto kKinds = column<ControllerKind>([](const ControllerEntry& e) { return e.kind; });
constexpr auto kNames = column<std::string_view>([](const ControllerEntry& e) { return e.name; });

const ControllerEntry* entryOf(ControllerKind k) {
    const auto i = static_cast<std::size_t>(k);
    return i < kControllers.size() ? &kControllers[i] : nullptr;
}

}  // namespace

std::span<const ControllerEntry> controllers() {
    return kControllers;
}

const ControllerEntry& controllerEntry(ControllerKind k) {
    if (const ControllerEntry* e = entryOf(k)) return *e;
    throw std::invalid_argument("controller kind " + std::to_string(static_cast<int>(k)) +
                                ": names no law");
}

const ControllerEntry* findController(std::string_view name) {
    for (const ControllerEntry& e : kControllers)
        if (e.name == name) return &e;
    return nullptr;
}

bool isGainSection(std::string_view section) {
    for (const ControllerEntry& e : kControllers)
        if (e.reads(section)) return true;
    return false;
}

std::span<const std::string_view> controllerNames() {
    return kNames;
}

std::span<const ControllerKind> allControllers() {
    return kKinds;
}

std::string_view toString(ControllerKind k) {
    const ControllerEntry* e = entryOf(k);
    return e ? e->name : "?";
}

bool parseController(std::string_view s, ControllerKind& out) {
    const ControllerEntry* e = findController(s);
    if (e) out = e->kind;
    return e != nullptr;
}

bool usesFuzzyModel(ControllerKind k) {
    const ControllerEntry* e = entryOf(k);
    return e && e->fuzzyModel;
}

std::unique_ptr<Controller> makeController(const ControlParams& p,
                                           std::shared_ptr<const NominalModel> model) {
    return controllerEntry(p.controller.kind).make(p, std::move(model));
}

}  // namespace sa
