#include "io/ScenarioIo.h"

#include "io/OptionText.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>

#include <climits>
#include <cmath>
#include <cstdio>

#include "io/AtomicFile.h"
#include "io/JsonWriter.h"
#include "io/ScenarioJson.h"
#include "io/StrictJson.h"
#include "params/Number.h"

namespace sa::io {

namespace {

const QString kPresetDir = QStringLiteral(":/scenarios/");

std::string describeJson(const QJsonValue& v) {
    switch (v.type()) {
        case QJsonValue::Null:
            return "null";
        case QJsonValue::Bool:
            return v.toBool() ? "true" : "false";
        case QJsonValue::Double:
            return number(v.toDouble());
        case QJsonValue::String:
            return jsonQuoted(v.toString().left(40).toStdString());
        case QJsonValue::Array:
            return "an array";
        case QJsonValue::Object:
            return "an object";
        default:
            return "undefined";
    }
}

// One line: control characters (a newline in a file name) are escaped.
std::string oneLine(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        if (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f) {
            out += c;
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned char>(c));
            out += buf;
        }
    }
    return out;
}

// Reads one section through its tables: every key must be a field or a choice of T.
template <class T>
void readSection(const QJsonObject& obj, std::string_view section, T& s, const QString& origin) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        const std::string name = it.key().toStdString();
        const std::string full = qualified(section, shownKey(it.key()));
        const QJsonValue v = it.value();
        auto refuse = [&](const std::string& why) {
            throw ScenarioError(origin, full, full + " = " + describeJson(v) + ": " + why);
        };
        if (const auto* c = findChoice<T>(name)) {
            if (!v.isString()) refuse("must be one of " + joinOptions(c->options));
            if (!c->set(s, v.toString().toStdString()))
                refuse("unknown option; one of " + joinOptions(c->options));
            continue;
        }
        const auto* f = findField<T>(name);
        if (!f) {
            std::vector<std::string_view> known;
            for (const auto& c : T::choices()) known.push_back(c.name);
            for (const auto& g : T::fields()) known.push_back(g.info.name);
            throw ScenarioError(
                origin, full,
                full + ": unknown field; " + std::string(section) + " has " + joinOptions(known));
        }
        if (f->isFlag()) {
            if (!v.isBool()) refuse("must be true or false");
            f->set(s, v.toBool() ? 1.0 : 0.0);
            continue;
        }
        if (!v.isDouble()) refuse("must be a number");
        const double x = v.toDouble();
        try {
            checkRange(section, f->info, x);  // before set(): an int member cannot hold 1e300
        } catch (const ValidationError& e) {
            throw ScenarioError(origin, e.field(), e.what());
        }
        if (f->info.integer && std::abs(x) > INT_MAX) refuse("too large for a whole number");
        f->set(s, x);
    }
}

std::vector<std::string_view> sectionNames() {
    std::vector<std::string_view> names;
    Scenario s;
    forEachSection(s, [&](std::string_view n, auto&) { names.push_back(n); });
    return names;
}

}  // namespace

ScenarioError::ScenarioError(const QString& file, std::string field, const std::string& message)
    : std::runtime_error(oneLine(file.toStdString() + ": " + message)),
      file_(file),
      field_(std::move(field)) {}

ScenarioFile parseScenario(const QByteArray& json, const QString& origin) {
    if (json.size() > kMaxScenarioBytes)
        throw ScenarioError(
            origin, "",
            "larger than " + std::to_string(kMaxScenarioBytes) + " bytes; a scenario is a few KB");
    QJsonValue doc;
    try {
        doc = parseStrictJson(json);
    } catch (const JsonSyntaxError& e) {
        throw ScenarioError(origin, "", e.what());
    }
    if (!doc.isObject()) throw ScenarioError(origin, "", "must be a JSON object {...}");

    ScenarioFile out;
    const QJsonObject root = doc.toObject();
    for (auto it = root.begin(); it != root.end(); ++it) {
        const std::string key = shownKey(it.key());
        const QJsonValue v = it.value();
        if (key == "schema") {
            if (!v.isDouble() || v.toDouble() != kSchemaVersion)
                throw ScenarioError(origin, key,
                                    "schema = " + describeJson(v) + ": this slidingarm reads " +
                                        "schema " + std::to_string(kSchemaVersion));
            continue;
        }
        if (key == "description") {
            if (!v.isString())
                throw ScenarioError(origin, key,
                                    "description = " + describeJson(v) + ": must be a string");
            const QString text = v.toString();
            for (const QChar c : text)
                if (c.category() == QChar::Other_Control || c == QChar::LineSeparator ||
                    c == QChar::ParagraphSeparator)
                    throw ScenarioError(origin, key,
                                        "description = " + describeJson(v) +
                                            ": must be one line, without line breaks or "
                                            "control characters");
            out.description = text;
            continue;
        }
        bool found = false;
        forEachSection(out.scenario, [&](std::string_view name, auto& section) {
            if (name != key) return;
            found = true;
            if (!v.isObject())
                throw ScenarioError(origin, key,
                                    key + " = " + describeJson(v) + ": must be an object {...}");
            readSection(v.toObject(), name, section, origin);
        });
        if (!found)
            throw ScenarioError(origin, key,
                                key + ": unknown section; sections are schema, description, " +
                                    joinOptions(sectionNames()));
    }
    try {
        validate(out.scenario);  // cross-field rules (alpha > beta, steps cap, ...)
    } catch (const ValidationError& e) {
        throw ScenarioError(origin, e.field(), e.what());
    }
    return out;
}

bool isPresetName(const QString& name) {
    if (name.isEmpty()) return false;
    for (const QChar c : name)
        if (!(c.isLetterOrNumber() && c.unicode() < 128) && c != u'-' && c != u'_') return false;
    return true;
}

QString presetPath(const QString& name) {
    return kPresetDir + name + QStringLiteral(".json");
}

ScenarioFile loadScenario(const QString& spec) {
    if (spec.trimmed().isEmpty())
        throw ScenarioError(QStringLiteral("SCENARIO = \"%1\"").arg(spec), "",
                            "must name a file or a :preset");
    // Messages show the name as typed, quoted when it holds spaces at its ends or
    // control characters (":paper\nsine" must not read as two lines or as a preset).
    const QString shown = QString::fromStdString(shownValue(spec));
    QString path = spec;
    if (spec.startsWith(':') && !spec.startsWith(QStringLiteral(":/"))) {
        path = presetPath(spec.mid(1));
        if (!isPresetName(spec.mid(1)) || !QFile::exists(path)) {
            QStringList names;
            for (const auto& p : presets()) names << ':' + p.name;
            throw ScenarioError(
                shown, "",
                "no such preset; presets are " + names.join(QStringLiteral(", ")).toStdString());
        }
    }
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) throw ScenarioError(shown, "", f.errorString().toStdString());
    // Read one byte more than the cap: size() is 0 for pipes and devices.
    const QByteArray bytes = f.read(kMaxScenarioBytes + 1);
    if (f.error() != QFileDevice::NoError)
        throw ScenarioError(shown, "", f.errorString().toStdString());
    return parseScenario(bytes, shown);
}

QString scenarioName(const QString& spec) {
    if (spec.startsWith(':') && !spec.startsWith(QStringLiteral(":/"))) return spec.mid(1);
    const QString base = QFileInfo(spec).completeBaseName();
    return base.isEmpty() ? QStringLiteral("scenario") : base;
}

QByteArray scenarioToJson(const Scenario& s, const QString& description) {
    JsonWriter w;
    w.beginObject();
    w.key("schema");
    w.value(kSchemaVersion);
    if (!description.isEmpty()) {
        w.key("description");
        w.value(description.toStdString());
    }
    writeSections(w, s);
    w.endObject();
    return w.bytes();
}

bool saveScenario(const QString& path, const Scenario& s, const QString& description,
                  QString* error) {
    return writeFileAtomically(path, scenarioToJson(s, description), error);
}

std::vector<PresetInfo> presets() {
    std::vector<PresetInfo> out;
    const QStringList files =
        QDir(kPresetDir).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
    for (const QString& file : files) {
        PresetInfo p;
        p.name = QFileInfo(file).completeBaseName();
        try {
            p.description = loadScenario(':' + p.name).description;
        } catch (const ScenarioError& e) {
            p.description = QStringLiteral("(broken: %1)").arg(QString::fromStdString(e.what()));
        }
        out.push_back(p);
    }
    return out;
}

}  // namespace sa::io
