#pragma once
/// @file ScenarioIo.h
/// Scenario files: strict JSON driven by the core's parameter tables, so a new
/// gain needs no change here. The format is documented in docs/cli.md and, for
/// machines, in resources/scenario.schema.json (`slidingarm schema`).

#include <QByteArray>
#include <QString>

#include <stdexcept>
#include <string>
#include <vector>

#include "sim/Scenario.h"

namespace sa::io {

/// The format version this build reads and writes (the top-level "schema" field).
inline constexpr int kSchemaVersion = 1;
/// Largest scenario file accepted, in bytes (1 MiB): a real one is about 3 KB.
inline constexpr qint64 kMaxScenarioBytes = 1 << 20;

/// A refused scenario. what() is one line: "<file>: <field> ...: <why>".
class ScenarioError : public std::runtime_error {
  public:
    ScenarioError(const QString& file, std::string field, const std::string& message);
    [[nodiscard]] const QString& file() const noexcept { return file_; }
    /// "section.name", the section, or "" when the fault is not one field's.
    [[nodiscard]] const std::string& field() const noexcept { return field_; }

  private:
    QString file_;
    std::string field_;
};

/// A scenario as read from a file, with its optional one-line description.
struct ScenarioFile {
    Scenario scenario;
    QString description;
};

/// Parses and validates JSON text; origin names the source in messages. Throws ScenarioError.
ScenarioFile parseScenario(const QByteArray& json, const QString& origin);

/// Reads a scenario from a path, or a preset when spec is ":name" (e.g. ":paper-sine").
/// Throws ScenarioError (missing file, too large, malformed, refused field).
ScenarioFile loadScenario(const QString& spec);

/// The scenario's short name for output directories: the preset name or the file's base name.
QString scenarioName(const QString& spec);

/// Complete JSON of every field, in table order: a saved file documents itself.
QByteArray scenarioToJson(const Scenario& s, const QString& description = {});

/// Writes scenarioToJson atomically (io/AtomicFile.h). Returns false and sets *error on failure.
bool saveScenario(const QString& path, const Scenario& s, const QString& description,
                  QString* error);

/// A shipped preset.
struct PresetInfo {
    QString name;         ///< as after ':' on the command line
    QString description;  ///< the preset's "description"
};

/// The presets embedded in the binary, sorted by name.
std::vector<PresetInfo> presets();

/// True when `name` can be a preset's name: ASCII letters, digits, '-' and '_' (no path).
bool isPresetName(const QString& name);

/// Qt resource path of preset `name`.
QString presetPath(const QString& name);

}  // namespace sa::io
