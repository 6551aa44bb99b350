#pragma once
/// @file FieldValue.h
/// A value for a scenario field from outside a file: `--set`, `--vary`, `--spread`,
/// `--train`, `--validate`, the window. Every such path checks it here, by the rules a
/// scenario file's value obeys (io/ScenarioIo.cpp reads files through the same
/// checkRange), so no path admits what another refuses.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/FieldPath.h"

namespace sa {

/// Throws ValidationError naming f's path when v may not be stored in f: not finite,
/// outside the range, a fraction for a whole-number field, other than 0 or 1 for a switch.
/// The message is the file reader's: "plant.substeps = 1.5: must be a whole number".
void checkFieldValue(const ScenarioField& f, double v);

/// Reads `text` as a value of f: a number, or `true`/`false` for a switch (as JSON
/// writes them). The value, or nullopt and *why (the one-line rule that refuses it).
std::optional<double> parseFieldValue(const ScenarioField& f, std::string_view text,
                                      std::string* why);

/// The fields one option (or one factor group) names, to refuse a field named twice:
/// which of the two values counts would be a guess.
class FieldsNamed {
  public:
    /// False when path was named before.
    bool add(const std::string& path);

  private:
    std::vector<std::string> paths_;
};

}  // namespace sa
