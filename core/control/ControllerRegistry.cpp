#include "control/ControllerRegistry.h"

#include <stdexcept>
#include <string>

#include "control/ComputedTorque.h"
#include "control/Controller.h"
#include "control/ExternalLaws.h"
#include "control/Fsmc.h"
#include "control/Nftsmc.h"
#include "control/Ntsmc.h"
#include "control/Smc.h"
#include "control/Sta.h"
#include "control/Tsmc.h"

namespace sa {

namespace {

/// The factory of a law whose constructor takes (args..., params, model).
template <class Law, auto... Args>
std::unique_ptr<Controller> make(const ControlParams& p, std::shared_ptr<const NominalModel> m) {
    return std::make_unique<Law>(Args..., p, std::move(m));
}

using K = ControllerKind;
using C = ControlParams;

// The sliding variables of the surfaces, per joint (the laws' own, eq. (9) for the NFTSMC).
double nftsmcSurface(const ControlParams& p, double e, double de) {
    return Nftsmc::slidingSurface(p.nftsmc, e, de);
}
double tsmcSurface(const ControlParams& p, double e, double de) {
    return Tsmc::slidingSurface(p.tsmc, e, de);
}
double ntsmcSurface(const ControlParams& p, double e, double de) {
    return Ntsmc::slidingSurface(p.ntsmc, e, de);
}
double linearSurface(const ControlParams& p, double e, double de) {
    return de + p.linear.lambda * e;
}

// The registry: one entry per law, in the order the comparison lists them and the enum
// declares them.
constexpr std::array kControllers{
    ControllerEntry{.kind = K::NftsmcT2,
                    .name = "nftsmc-t2",
                    .title = "Nonsingular fast terminal SMC, type-2 fuzzy model",
                    .fuzzyModel = true,
                    .surface = &nftsmcSurface,
                    .sections = sectionsOf<&C::reaching, &C::nftsmc>(),
                    .tunable = {gainOf<&ReachingParams::k01>(), gainOf<&ReachingParams::k02>(),
                                gainOf<&ControllerChoice::boundaryLayer>(),
                                gainOf<&NftsmcParams::k1>(), gainOf<&NftsmcParams::k2>(),
                                gainOf<&NftsmcParams::alpha>(), gainOf<&NftsmcParams::beta>()},
                    .make = &make<Nftsmc, K::NftsmcT2>},
    ControllerEntry{.kind = K::Nftsmc,
                    .name = "nftsmc",
                    .title = "Nonsingular fast terminal SMC, exact model",
                    .surface = &nftsmcSurface,
                    .sections = sectionsOf<&C::reaching, &C::nftsmc>(),
                    .tunable = {gainOf<&ReachingParams::k01>(), gainOf<&ReachingParams::k02>(),
                                gainOf<&ControllerChoice::boundaryLayer>(),
                                gainOf<&NftsmcParams::k1>(), gainOf<&NftsmcParams::k2>(),
                                gainOf<&NftsmcParams::alpha>(), gainOf<&NftsmcParams::beta>()},
                    .make = &make<Nftsmc, K::Nftsmc>},
    ControllerEntry{
        .kind = K::Fsmc,
        .name = "fsmc",
        .title = "Adaptive fuzzy SMC, model-free (Hamzaoui et al. 2004)",
        .modelFree = true,
        .stateName = "Adaptive parameters ‖θ‖",
        .surface = &linearSurface,
        .sections = sectionsOf<&C::reaching, &C::linear, &C::fsmc>(),
        .tunable = {gainOf<&LinearSurfaceParams::lambda>(), gainOf<&ReachingParams::k01>(),
                    gainOf<&ControllerChoice::boundaryLayer>(), gainOf<&FsmcParams::gammaF>(),
                    gainOf<&FsmcParams::gammaG>(), gainOf<&FsmcParams::gammaK>()},
        .make = &make<Fsmc>},
    ControllerEntry{.kind = K::Tsmc,
                    .name = "tsmc",
                    .title = "Terminal SMC",
                    .surface = &tsmcSurface,
                    .sections = sectionsOf<&C::reaching, &C::tsmc>(),
                    .tunable = {gainOf<&ReachingParams::k01>(), gainOf<&ReachingParams::k02>(),
                                gainOf<&ControllerChoice::boundaryLayer>(),
                                gainOf<&TsmcParams::b>(), gainOf<&TsmcParams::gamma>()},
                    .make = &make<Tsmc>},
    ControllerEntry{.kind = K::Ntsmc,
                    .name = "ntsmc",
                    .title = "Nonsingular terminal SMC (Feng, Yu, Man 2002)",
                    .surface = &ntsmcSurface,
                    .sections = sectionsOf<&C::reaching, &C::ntsmc>(),
                    .tunable = {gainOf<&ReachingParams::k01>(), gainOf<&ReachingParams::k02>(),
                                gainOf<&ControllerChoice::boundaryLayer>(),
                                gainOf<&NtsmcParams::b>(), gainOf<&NtsmcParams::pq>()},
                    .make = &make<Ntsmc>},
    ControllerEntry{
        .kind = K::Smc,
        .name = "smc",
        .title = "Classic SMC with a boundary layer (Slotine & Li)",
        .surface = &linearSurface,
        .sections = sectionsOf<&C::reaching, &C::linear>(),
        .tunable = {gainOf<&LinearSurfaceParams::lambda>(), gainOf<&ReachingParams::k01>(),
                    gainOf<&ReachingParams::k02>(), gainOf<&ControllerChoice::boundaryLayer>()},
        .make = &make<Smc>},
    ControllerEntry{.kind = K::Ctc,
                    .name = "ctc",
                    .title = "Computed torque with a PD loop",
                    .sections = sectionsOf<&C::ctc>(),
                    .tunable = {gainOf<&CtcParams::kp>(), gainOf<&CtcParams::kd>()},
                    .make = &make<ComputedTorque>},
    ControllerEntry{.kind = K::Sta,
                    .name = "sta",
                    .title = "Super-twisting algorithm (Levant 1993)",
                    .stateName = "Integral term |v|",
                    .surface = &linearSurface,
                    .sections = sectionsOf<&C::linear, &C::sta>(),
                    .tunable = {gainOf<&LinearSurfaceParams::lambda>(), gainOf<&StaParams::L>(),
                                gainOf<&StaParams::c1>(), gainOf<&StaParams::c2>()},
                    .make = &make<Sta>},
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
constexpr auto kTitles = column<std::string_view>([](const ControllerEntry& e) { return e.title; });

const ControllerEntry* entryOf(ControllerKind k) {
    const auto i = static_cast<std::size_t>(k);
    return i < kControllers.size() ? &kControllers[i] : externalEntry(k);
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
    return findExternal(name);
}

bool isGainSection(ControlSections section) {
    for (const ControllerEntry& e : kControllers)
        if (e.reads(section)) return true;
    return false;
}

std::span<const std::string_view> controllerNames() {
    return kNames;
}

std::span<const std::string_view> controllerTitles() {
    return kTitles;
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
