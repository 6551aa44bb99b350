#pragma once
/// @file StudyFolder.h
/// A finished study's folder read back (docs/study.md, "What it writes"): its plan's
/// objective and budget from study.json, the verdict of report.md, each law's ranking from
/// laws.csv, the fronts from front.csv and the tuned scenario of each law.

#include <QString>
#include <optional>
#include <vector>

namespace sa::ui {

/// One law of laws.csv, as the ranking shows it.
struct StudyLaw {
    QString name;  ///< the controller, as the files spell it ("nftsmc-t2")
    int place = 0;
    int stressPlace = 0;
    double validationMedian = 0.0;  ///< median objective over the validation runs
    int validationRuns = 0;
    int validationHeld = 0;  ///< validation runs on which the budget held
    QString tunedPath;       ///< DIR/tuned/NAME.json: the law at its best seed's gains
};

/// One point of front.csv.
struct StudyFrontPoint {
    QString law;
    double chatteringLimit = 0.0;
    bool budgetMet = false;
    double chattering = 0.0;
    double objective = 0.0;
    bool onFront = false;        ///< no other point of its law is better in both
    bool onCommonFront = false;  ///< no point of any law is better in both
};

struct StudyFolder {
    QString dir;
    QString scenario;   ///< the SCENARIO the study ran on
    QString objective;  ///< "steadyRms", "rms", "iae" or "itae"
    QString budget;     ///< as given, "maxTorque<=25,chattering<=30"
    /// The "## Verdict" section of report.md, Markdown, without its heading.
    QString verdict;
    std::vector<StudyLaw> laws;  ///< in laws.csv's order
    std::vector<StudyFrontPoint> front;
};

/// Reads the finished study in dir; nullopt and *error naming the file when dir holds no
/// study.json, a shard's, or a missing or damaged file of a finished study.
[[nodiscard]] std::optional<StudyFolder> readStudyFolder(const QString& dir, QString* error);

}  // namespace sa::ui
