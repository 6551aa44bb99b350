#pragma once
/// @file ExternalLaws.h
/// Laws defined outside the core at run time (the Python module's): each gets a kind past
/// the registry's table, an entry that controllerEntry(), findController() and the scenario
/// reader accept as they accept a built-in law's, and a factory the caller provides. Its
/// gains are the entry's tunables and scenario fields "law.gain" (sim/FieldPath.h), held in
/// ControlParams::external, so sweeps and tunings vary them as they vary a built-in gain. The
/// command line and the window register none, so for them the registry is the table alone.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "control/ControllerRegistry.h"

namespace sa {

/// One gain of an external law: its name, the range a tuning searches and its value when
/// the scenario does not set it.
struct ExternalGain {
    std::string name;
    double lo = 0.0, hi = 1.0, value = 0.0;
};

/// Builds an external law for one run from the scenario's gains (ControlParams::external).
using ExternalFactory = std::function<std::unique_ptr<Controller>(const ControlParams&)>;

/// Registers the law `name`, or gives an already registered one new gains and a new factory
/// (it keeps its kind and title); returns its kind. Throws std::invalid_argument when name is
/// empty, a built-in law's, or names more gains than ExternalGains holds. Safe to call while runs
/// go on.
ControllerKind registerExternalLaw(const std::string& name, const std::string& title,
                                   std::vector<ExternalGain> gains, ExternalFactory make);

/// The entry of the external law k, or nullptr when k is no external law.
const ControllerEntry* externalEntry(ControllerKind k);
/// The entry of the external law called name, or nullptr.
const ControllerEntry* findExternal(std::string_view name);
/// An external law's gain as a scenario field sees it: "law.gain" is its path. The names
/// view the registration's strings, valid until the law is registered anew.
struct ExternalGainSlot {
    ControllerKind law{};
    std::string_view lawName, gainName;
    std::size_t index = 0;  ///< in ControlParams::external
    double lo = 0.0, hi = 1.0, value = 0.0;
};
/// The external gain g stands for (a tunable of an external law's entry), or nullopt.
std::optional<ExternalGainSlot> externalGain(const ControlGain& g);
/// The external gain at "law.gain", or nullopt.
std::optional<ExternalGainSlot> externalGain(std::string_view path);
/// True when k is an external law's kind.
bool isExternal(ControllerKind k);

}  // namespace sa
