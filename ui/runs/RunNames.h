#pragma once
/// @file RunNames.h
/// The names the Runs table and the legends show: each run's difference from the loaded
/// scenario, less what every run of the set shares (a lesson's common start, say), so that
/// the names are short and tell the runs apart.

#include <string>
#include <vector>

namespace sa::ui {

/// The names without the clauses (", "-separated, after the controller's) that all of
/// them hold; one name, or none, comes back whole.
/// {"smc, q₁(0) = 1.2 rad", "nftsmc, q₁(0) = 1.2 rad"} → {"smc", "nftsmc"}.
[[nodiscard]] std::vector<std::string> distinctNames(const std::vector<std::string>& names);

}  // namespace sa::ui
