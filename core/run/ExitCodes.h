#pragma once
/// @file ExitCodes.h
/// What `slidingarm` returns, its headless commands and the window alike; documented in
/// docs/cli.md and in each --help.

namespace sa {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   ///< could not write the output
inline constexpr int kExitBadInput = 2;  ///< the message names the file, the field and why
inline constexpr int kExitDiverged = 3;  ///< what was recorded until then is still written
/// `tune`: no evaluated point met the budget; the closest one is written.
inline constexpr int kExitBudgetUnmet = 4;

}  // namespace sa
