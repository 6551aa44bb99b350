#pragma once
/// @file RecentRms.h
/// The RMS tracking error over the last seconds of a run, beside the one since the
/// reset: the whole-run figure barely moves after a gain change, this one shows it.

#include <array>
#include <optional>
#include <span>

#include "sim/Sample.h"

namespace sa::ui {

/// sqrt(mean e²) per joint over the samples with t ≥ (the last sample's t) − seconds,
/// as the metrics' rmsError over samples equally spaced in time; none when there
/// are no samples.
[[nodiscard]] std::optional<std::array<double, 2>> recentRms(std::span<const Sample> samples,
                                                             double seconds);

}  // namespace sa::ui
