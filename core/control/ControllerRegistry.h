#pragma once
/// @file ControllerRegistry.h
/// The controllers on offer, as one table (ControllerRegistry.cpp). The factory, the
/// scenario files, the command line, the schema and the window all read it: a new law
/// is its own files, its enumerator, gains and section in ControlParams.h and one entry
/// in the table.

#include <array>
#include <memory>
#include <span>
#include <string_view>

#include "control/ControlParams.h"

namespace sa {

class Controller;
class NominalModel;

/// One control law as everything outside its own files sees it.
struct ControllerEntry {
    /// Builds the law on a nominal model; throws std::invalid_argument when there is none
    /// and the law is not modelFree.
    using Factory = std::unique_ptr<Controller> (*)(const ControlParams&,
                                                    std::shared_ptr<const NominalModel>);

    ControllerKind kind;
    std::string_view name;   ///< in scenario files and on the command line, e.g. "nftsmc-t2"
    std::string_view title;  ///< for people, e.g. "Nonsingular fast terminal SMC, type-2 ..."
    /// True when the law runs on the type-2 fuzzy nominal model (the scenario's "fuzzy"
    /// section); every other law runs on the exact nominal model.
    bool fuzzyModel = false;
    /// True when the law reads no nominal model at all (fsmc): its factory accepts none.
    bool modelFree = false;
    /// What the law's state is, when it has one (Controller::advance): the norm per
    /// joint that Controller::stateNorm() gives, e.g. "|v|"; empty for a stateless law.
    std::string_view stateName{};
    /// The law's sliding variable S(e, ė) of one joint (increasing in ė), or null for a
    /// law without a surface (ctc): what the phase plane draws as S = 0.
    double (*surface)(const ControlParams&, double e, double de) = nullptr;
    /// The sections of ControlParams whose gains the law reads, e.g.
    /// sectionsOf<&ControlParams::reaching, &ControlParams::tsmc>().
    ControlSections sections{};
    /// The gains `slidingarm tune` searches: the law's own surface and law gains, and of
    /// the shared reaching law (eq. 18) k₀₁, k₀₂ and the boundary layer φ where the law
    /// reads them. The bound a₀ + a₁‖q‖ + a₂‖q̇‖² of eq. (8) is a statement about the
    /// plant, not a gain, and caps and projection bounds (tsmc.maxSingular, fsmc's fMax,
    /// gMin, gMax, g0, kMax) are safeguards: neither is tuned. The slots after the last
    /// one stay empty.
    std::array<ControlGain, 8> tunable{};
    Factory make = nullptr;

    /// The gains in `tunable`, without the empty slots.
    [[nodiscard]] constexpr std::span<const ControlGain> tunableGains() const {
        std::size_t n = 0;
        while (n < tunable.size() && tunable[n].member) ++n;
        return {tunable.data(), n};
    }
    /// True when the law reads every section of `s` (and s is not empty).
    [[nodiscard]] constexpr bool reads(ControlSections s) const { return sections.has(s); }
};

/// Every law, in the order the comparison table lists them.
std::span<const ControllerEntry> controllers();
/// The entry of k (a law of the table or one registered at run time, ExternalLaws.h);
/// throws std::invalid_argument for a value that names no law.
const ControllerEntry& controllerEntry(ControllerKind k);
/// The entry called `name` (of the table, else an external law's), or nullptr.
const ControllerEntry* findController(std::string_view name);
/// True when some law reads the section `s` of ControlParams; such a section matters
/// only while one of its laws runs.
bool isGainSection(ControlSections s);

/// The names of controllers(), in its order: the options of controller.kind.
std::span<const std::string_view> controllerNames();
/// The titles of controllers(), in its order: the options' titles of controller.kind.
std::span<const std::string_view> controllerTitles();
/// The kinds of controllers(), in its order.
std::span<const ControllerKind> allControllers();
/// The name of k, "?" for a value that names no law.
std::string_view toString(ControllerKind k);
/// Sets out to the law called s; returns false (out unchanged) for any other s.
bool parseController(std::string_view s, ControllerKind& out);
/// True for a law that runs on the type-2 fuzzy nominal model (nftsmc-t2).
bool usesFuzzyModel(ControllerKind k);

}  // namespace sa
