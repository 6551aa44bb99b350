#pragma once
/// @file StudyVerdict.h
/// A study's verdict in plain words: which law is best where, with what confidence, and
/// whether the paper's ranking (its Table I: the proposed nftsmc-t2 ahead of tsmc, tsmc
/// ahead of fsmc) holds.

#include <string>
#include <vector>

#include "study/StudySettings.h"
#include "study/StudySummary.h"

namespace sa {

/// The verdict as Markdown paragraphs (a bulleted list), every figure from `summary`.
[[nodiscard]] std::vector<std::string> studyVerdict(const StudySummary& summary,
                                                    const StudySettings& settings);

/// v to `digits` significant digits ("%g"), "–" for a missing (NaN) figure: how the
/// verdict and the report write a number.
[[nodiscard]] std::string studyFigure(double v, int digits);

/// "fsmc, sta and smc": names joined for a sentence.
[[nodiscard]] std::string joinedNames(const std::vector<ControllerKind>& laws);

}  // namespace sa
