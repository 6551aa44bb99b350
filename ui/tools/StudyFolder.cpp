#include "tools/StudyFolder.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStringList>
#include <algorithm>
#include <cmath>
#include <limits>

namespace sa::ui {

namespace {

// A table of a study's CSV: its header and rows, every row as wide as the header.
struct CsvTable {
    QString file;  // DIR/NAME.csv, for messages
    QStringList header;
    std::vector<QStringList> rows;

    [[nodiscard]] int column(const QString& name) const { return int(header.indexOf(name)); }
};

// The cells of one line; a cell in quotes may hold commas and doubled quotes.
QStringList cellsOf(const QString& line) {
    QStringList cells;
    QString cell;
    bool quoted = false;
    for (qsizetype i = 0; i < line.size(); ++i) {
        const QChar c = line[i];
        if (quoted) {
            if (c == u'"' && i + 1 < line.size() && line[i + 1] == u'"') {
                cell += u'"';
                ++i;
            } else if (c == u'"') {
                quoted = false;
            } else {
                cell += c;
            }
        } else if (c == u'"') {
            quoted = true;
        } else if (c == u',') {
            cells << cell;
            cell.clear();
        } else {
            cell += c;
        }
    }
    cells << cell;
    return cells;
}

bool readText(const QString& path, QString& out, QString* error) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        *error = path + QStringLiteral(": ") + f.errorString();
        return false;
    }
    out = QString::fromUtf8(f.readAll());
    return true;
}

// The table in path, which must have every column of `needed`.
std::optional<CsvTable> readCsv(const QString& path, const QStringList& needed, QString* error) {
    QString text;
    if (!readText(path, text, error)) return std::nullopt;
    CsvTable t;
    t.file = path;
    QStringList lines = text.split(u'\n');
    if (!lines.isEmpty() && lines.last().isEmpty()) lines.removeLast();
    if (lines.isEmpty()) {
        *error = path + QStringLiteral(": empty");
        return std::nullopt;
    }
    t.header = cellsOf(lines.first());
    for (const QString& c : needed)
        if (t.column(c) < 0) {
            *error = path + QStringLiteral(": no column \"%1\" in its header").arg(c);
            return std::nullopt;
        }
    for (qsizetype i = 1; i < lines.size(); ++i) {
        QStringList cells = cellsOf(lines[i]);
        if (cells.size() != t.header.size()) {
            *error = path + QStringLiteral(": line %1 has %2 cells, its header %3")
                                .arg(i + 1)
                                .arg(cells.size())
                                .arg(t.header.size());
            return std::nullopt;
        }
        t.rows.push_back(std::move(cells));
    }
    return t;
}

// Reads a row's cells by column name; the first bad cell is kept for the message.
class RowReader {
  public:
    RowReader(const CsvTable& t, std::size_t row) : t_(t), row_(row) {}

    QString text(const QString& column) const { return t_.rows[row_][t_.column(column)]; }
    int integer(const QString& column) {
        bool ok = false;
        const int v = text(column).toInt(&ok);
        if (!ok) fail(column);
        return v;
    }
    // The files write "nan" for a figure no run has (steady RMS of a short run).
    double number(const QString& column) {
        const QString s = text(column);
        if (s == QLatin1String("nan") || s == QLatin1String("-nan"))
            return std::numeric_limits<double>::quiet_NaN();
        bool ok = false;
        const double v = s.toDouble(&ok);
        if (!ok) fail(column);
        return v;
    }
    bool yesNo(const QString& column) {
        const QString s = text(column);
        if (s != QLatin1String("yes") && s != QLatin1String("no")) fail(column);
        return s == QLatin1String("yes");
    }
    // Empty when every cell read was good, else the message naming the first bad one.
    [[nodiscard]] const QString& error() const { return error_; }

  private:
    void fail(const QString& column) {
        if (error_.isEmpty())
            error_ = t_.file + QStringLiteral(": line %1: \"%2\" is not a %3")
                                   .arg(row_ + 2)
                                   .arg(text(column), column);
    }
    const CsvTable& t_;
    std::size_t row_;
    QString error_;
};

// The "## Verdict" section of report.md, without its heading.
QString verdictOf(const QString& report) {
    const QStringList lines = report.split(u'\n');
    QStringList out;
    bool in = false;
    for (const QString& line : lines) {
        if (line.startsWith(QLatin1String("## "))) {
            if (in) break;
            in = line.trimmed() == QLatin1String("## Verdict");
            continue;
        }
        if (in) out << line;
    }
    return out.join(u'\n').trimmed();
}

bool readLaws(const QDir& d, StudyFolder& s, QString* error) {
    const auto t = readCsv(d.filePath(QStringLiteral("laws.csv")),
                           {"controller", "place", "stressPlace", "validationRuns",
                            "validationBudgetHeld", "validationObjectiveMedian"},
                           error);
    if (!t) return false;
    for (std::size_t i = 0; i < t->rows.size(); ++i) {
        RowReader r(*t, i);
        StudyLaw l;
        l.name = r.text("controller");
        l.place = r.integer("place");
        l.stressPlace = r.integer("stressPlace");
        l.validationRuns = r.integer("validationRuns");
        l.validationHeld = r.integer("validationBudgetHeld");
        l.validationMedian = r.number("validationObjectiveMedian");
        if (!r.error().isEmpty()) {
            *error = r.error();
            return false;
        }
        l.tunedPath = d.filePath(QStringLiteral("tuned/%1.json").arg(l.name));
        if (!QFile::exists(l.tunedPath)) {
            *error = l.tunedPath + QStringLiteral(": missing (laws.csv lists %1)").arg(l.name);
            return false;
        }
        s.laws.push_back(l);
    }
    if (s.laws.empty()) {
        *error = t->file + QStringLiteral(": no law");
        return false;
    }
    return true;
}

bool readFront(const QDir& d, StudyFolder& s, QString* error) {
    const auto t = readCsv(d.filePath(QStringLiteral("front.csv")),
                           {"controller", "chatteringLimit", "budgetMet", "chattering", "objective",
                            "onFront", "onCommonFront"},
                           error);
    if (!t) return false;
    for (std::size_t i = 0; i < t->rows.size(); ++i) {
        RowReader r(*t, i);
        StudyFrontPoint p;
        p.law = r.text("controller");
        p.chatteringLimit = r.number("chatteringLimit");
        p.budgetMet = r.yesNo("budgetMet");
        p.chattering = r.number("chattering");
        p.objective = r.number("objective");
        p.onFront = r.yesNo("onFront");
        p.onCommonFront = r.yesNo("onCommonFront");
        if (!r.error().isEmpty()) {
            *error = r.error();
            return false;
        }
        const bool known = std::any_of(s.laws.begin(), s.laws.end(),
                                       [&](const StudyLaw& l) { return l.name == p.law; });
        if (!known) {
            *error = t->file +
                     QStringLiteral(": line %1: %2 is no law of laws.csv").arg(i + 2).arg(p.law);
            return false;
        }
        s.front.push_back(p);
    }
    return true;
}

}  // namespace

std::optional<StudyFolder> readStudyFolder(const QString& dir, QString* error) {
    QString ignored;
    if (error == nullptr) error = &ignored;
    const QDir d(dir);
    StudyFolder s;
    s.dir = d.absolutePath();
    const QString recordPath = d.filePath(QStringLiteral("study.json"));
    if (!QFile::exists(recordPath)) {
        *error = recordPath + QStringLiteral(": missing; not a study's folder");
        return std::nullopt;
    }
    QString text;
    if (!readText(recordPath, text, error)) return std::nullopt;
    QJsonParseError parse{};
    const QJsonDocument doc = QJsonDocument::fromJson(text.toUtf8(), &parse);
    if (!doc.isObject()) {
        *error =
            recordPath + QStringLiteral(": not a study's record (%1)").arg(parse.errorString());
        return std::nullopt;
    }
    const QJsonObject record = doc.object();
    const QString status = record.value(QStringLiteral("status")).toString();
    if (status == QLatin1String("shard")) {
        const QJsonArray tasks = record.value(QStringLiteral("tasks")).toArray();
        *error = recordPath + QStringLiteral(
                                  ": a shard (tasks %1 to %2 of %3), not a finished "
                                  "study; merge the shards first (study --merge)")
                                  .arg(tasks.at(0).toInt())
                                  .arg(tasks.at(1).toInt())
                                  .arg(tasks.at(2).toInt());
        return std::nullopt;
    }
    if (status != QLatin1String("finished")) {
        *error = recordPath + QStringLiteral(": status \"%1\", not \"finished\"").arg(status);
        return std::nullopt;
    }
    s.scenario = record.value(QStringLiteral("scenario")).toString();
    s.objective = record.value(QStringLiteral("objective")).toString();
    s.budget = record.value(QStringLiteral("budget")).toString();

    QString report;
    if (!readText(d.filePath(QStringLiteral("report.md")), report, error)) return std::nullopt;
    s.verdict = verdictOf(report);
    if (s.verdict.isEmpty()) {
        *error = d.filePath(QStringLiteral("report.md")) + QStringLiteral(": no \"## Verdict\"");
        return std::nullopt;
    }
    if (!readLaws(d, s, error) || !readFront(d, s, error)) return std::nullopt;
    return s;
}

}  // namespace sa::ui
