#include "cli/StudyFiles.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

#include "io/JsonWriter.h"
#include "io/ScenarioIo.h"
#include "params/Number.h"

namespace sa::cli {

namespace {

std::string num(double v) {
    return number(v, NumberForm::Shortest);
}

QByteArray bytes(const std::string& s) {
    return QByteArray::fromStdString(s);
}

/// A CSV cell: quoted when it holds a comma or a quote.
std::string cell(const std::string& s) {
    if (s.find_first_of(",\"") == std::string::npos) return s;
    std::string out = "\"";
    for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + '"';
}

}  // namespace

std::string studyPlan(const Scenario& base, const StudySettings& s) {
    std::string plan = "slidingarm " SLIDINGARM_VERSION "\nscenario ";
    plan += io::scenarioToJson(base).toStdString();
    plan += "\ncontrollers";
    for (const ControllerKind k : s.controllers) plan += ' ' + std::string(toString(k));
    plan += "\nseeds " + std::to_string(s.seeds) + " from " + std::to_string(s.firstSeed);
    plan += "\nobjective " + std::string(toString(s.objective)) + " aggregate " +
            std::string(toString(s.aggregate));
    plan += "\nbudget";
    for (const Budget& b : s.budgets)
        plan += ' ' + std::string(toString(b.metric)) + "<=" + num(b.limit);
    plan += "\nevaluations per gain " + std::to_string(s.evaluationsPerGain);
    plan +=
        "\nconvergence " + std::to_string(s.convergenceWindow) + ' ' + num(s.convergenceTolerance);
    plan += "\nenvelope " + s.envelope.text();
    plan += "\nvalidation " + std::to_string(s.validationCount) + " stress " +
            std::to_string(s.stressCount) + " draw seed " + std::to_string(s.drawSeed);
    plan += "\nfronts";
    for (const double c : s.frontLimits) plan += ' ' + num(c);
    plan += "\nlevel " + num(s.level) + '\n';
    return plan;
}

QByteArray studyRecord(const StudyInputs& in, std::size_t first, std::size_t end,
                       const QStringList& files) {
    io::JsonWriter w;
    w.beginObject();
    w.key("slidingarm");
    w.value(SLIDINGARM_VERSION);
    w.key("scenario");
    w.value(in.spec.toStdString());
    w.key("status");
    w.value(first == 0 && end == in.tasks ? "finished" : "shard");
    w.key("tasks");
    w.beginArray();
    w.value(static_cast<double>(first));
    w.value(static_cast<double>(end));
    w.value(static_cast<double>(in.tasks));
    w.endArray();
    w.key("objective");
    w.value(toString(in.settings.objective));
    w.key("budget");
    w.value(in.settings.budgetText);
    w.key("envelope");
    w.value(in.settings.envelope.text());
    w.key("plan");
    w.value(in.plan);
    w.key("files");
    w.beginArray();
    for (const QString& f : files) w.value(f.toStdString());
    w.endArray();
    w.endObject();
    return w.bytes();
}

std::optional<ShardRows> readShard(const QString& dir, const StudyInputs& in, QString* error) {
    const QDir d(dir);
    const auto read = [&](const QString& name, QByteArray& out) {
        QFile f(d.filePath(name));
        if (!f.open(QIODevice::ReadOnly)) {
            *error = d.filePath(name) + QStringLiteral(": ") + f.errorString();
            return false;
        }
        out = f.readAll();
        return true;
    };
    QByteArray record, searches, scenarios;
    if (!read(QStringLiteral("study.json"), record) ||
        !read(QStringLiteral("searches.csv"), searches) ||
        !read(QStringLiteral("scenarios.csv"), scenarios))
        return std::nullopt;
    const QJsonObject o = QJsonDocument::fromJson(record).object();
    const QString where = d.filePath(QStringLiteral("study.json")) + QStringLiteral(": ");
    if (o[QStringLiteral("plan")].toString().toStdString() != in.plan) {
        *error = where + QStringLiteral(
                             "another plan (scenario, options or version) than this "
                             "merge's; give --merge the shards' options");
        return std::nullopt;
    }
    const QJsonArray tasks = o[QStringLiteral("tasks")].toArray();
    ShardRows rows;
    rows.first = static_cast<std::size_t>(tasks[0].toDouble());
    rows.end = static_cast<std::size_t>(tasks[1].toDouble());
    if (tasks.size() != 3 || rows.first >= rows.end || rows.end > in.tasks) {
        *error = where + QStringLiteral("'tasks' is not a part of the plan's %1").arg(in.tasks);
        return std::nullopt;
    }
    std::string why;
    auto s = parseSearchesCsv(searches.toStdString(), &why);
    if (!s) {
        *error = d.filePath(QStringLiteral("searches.csv")) + QStringLiteral(": ") +
                 QString::fromStdString(why);
        return std::nullopt;
    }
    auto c = parseScenariosCsv(scenarios.toStdString(), &why);
    if (!c) {
        *error = d.filePath(QStringLiteral("scenarios.csv")) + QStringLiteral(": ") +
                 QString::fromStdString(why);
        return std::nullopt;
    }
    // Its rows are exactly its tasks, in order, each scenario row after its search.
    std::size_t next = rows.first;
    for (const SearchRecord& r : *s)
        if (r.task != next++) {
            *error = d.filePath(QStringLiteral("searches.csv")) +
                     QStringLiteral(": task %1 where %2 was due").arg(r.task).arg(next - 1);
            return std::nullopt;
        }
    if (next != rows.end) {
        *error = d.filePath(QStringLiteral("searches.csv")) +
                 QStringLiteral(": ends at task %1, not %2").arg(next).arg(rows.end);
        return std::nullopt;
    }
    for (const ScenarioRecord& r : *c)
        if (r.task < rows.first || r.task >= rows.end) {
            *error = d.filePath(QStringLiteral("scenarios.csv")) +
                     QStringLiteral(": a row of task %1, outside the shard").arg(r.task);
            return std::nullopt;
        }
    rows.records.searches = std::move(*s);
    rows.records.scenarios = std::move(*c);
    return rows;
}

QByteArray lawsCsv(const StudySummary& s) {
    std::string out =
        "controller,place,stressPlace,searches,searchesMetBudget,converged,evaluationsMin,"
        "evaluationsMax,cap,stoppedOverBudget,objectiveMean,objectiveSd,objectiveBest,"
        "objectiveWorst";
    for (const char* set : {"validation", "stress"})
        for (const char* col :
             {"Runs", "BudgetHeld", "Diverged", "ObjectiveMedian", "ObjectiveMean", "SteadyRms",
              "Rms", "Settling", "Chattering", "MaxTorque"})
            out += std::string(",") + set + col;
    out += '\n';
    for (const LawSummary& l : s.laws) {
        out += std::string(toString(l.law)) + ',' + std::to_string(l.place) + ',' +
               std::to_string(l.stressPlace) + ',' + std::to_string(l.searches) + ',' +
               std::to_string(l.searchesMet) + ',' + std::to_string(l.converged) + ',' +
               std::to_string(l.evaluationsMin) + ',' + std::to_string(l.evaluationsMax) + ',' +
               std::to_string(l.cap) + ',' + std::to_string(l.overBudget) + ',' +
               num(l.meanObjective) + ',' + num(l.sdObjective) + ',' + num(l.bestObjective) + ',' +
               num(l.worstObjective);
        for (const SetSummary* v : {&l.validation, &l.stress})
            out += ',' + std::to_string(v->runs) + ',' + std::to_string(v->held) + ',' +
                   std::to_string(v->diverged) + ',' + num(v->medianObjective) + ',' +
                   num(v->meanObjective) + ',' + num(v->meanSteadyRms) + ',' + num(v->meanRms) +
                   ',' + num(v->meanSettling) + ',' + num(v->meanChattering) + ',' +
                   num(v->maxTorque);
        out += '\n';
    }
    return bytes(out);
}

QByteArray pairsCsv(const StudySummary& s, const StudySettings& st) {
    std::string out = "set,a,b,medianDifference,pValue,holmP,significant,lower\n";
    for (const auto& [set, ranking] :
         {std::pair{"validation", &s.validationRanking}, std::pair{"stress", &s.stressRanking}})
        for (const PairComparison& p : ranking->pairs) {
            const std::string a(toString(s.laws[p.a].law)), b(toString(s.laws[p.b].law));
            out += std::string(set) + ',' + a + ',' + b + ',' + num(p.medianDifference) + ',' +
                   num(p.pValue) + ',' + num(p.adjustedP) + ',' + (p.significant ? "yes" : "no") +
                   ',' + (p.significant ? (p.aLower ? a : b) : std::string()) + '\n';
        }
    (void)st;
    return bytes(out);
}

QByteArray frontCsv(const StudySummary& s) {
    std::string out =
        "controller,chatteringLimit,budgetMet,chattering,objective,onFront,onCommonFront\n";
    for (const FrontPoint& p : s.fronts)
        out += std::string(toString(p.law)) + ',' + num(p.limit) + ',' +
               (p.budgetMet ? "yes" : "no") + ',' + num(p.chattering) + ',' + num(p.tracking) +
               ',' + (p.onFront ? "yes" : "no") + ',' + (p.onCommonFront ? "yes" : "no") + '\n';
    return bytes(out);
}

QByteArray setsCsv(const StudySets& sets) {
    std::string out = "set,scenario,changes\n";
    const auto rows = [&](const char* name, const std::vector<SetPoint>& points) {
        for (std::size_t i = 0; i < points.size(); ++i)
            out +=
                std::string(name) + ',' + std::to_string(i) + ',' + cell(points[i].label()) + '\n';
    };
    rows("training", sets.trainingPoints);
    rows("validation", sets.validationPoints);
    rows("stress", sets.stressPoints);
    return bytes(out);
}

}  // namespace sa::cli
