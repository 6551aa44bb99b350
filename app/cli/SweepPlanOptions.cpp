#include "cli/SweepPlanOptions.h"

#include <QRegularExpression>

#include <cmath>

#include "cli/CommandLine.h"
#include "params/Number.h"
#include "sim/FieldValue.h"

namespace sa::cli {

namespace {

QString rangeText(const ScenarioField& f) {
    return QString::fromStdString(f.info.range.describe());
}

// The numeric field a --vary or --spread names, or the refusal.
std::optional<ScenarioField> fieldOf(const QString& option, const QString& spec,
                                     const QString& path, QString* error) {
    FieldLookup kind{};
    std::optional<ScenarioField> f = findScenarioField(path.toStdString(), &kind);
    if (f && !f->flag) return f;
    const QString why = kind == FieldLookup::Choice || (f && f->flag)
                            ? QStringLiteral("%1 is not a number (a choice or a switch)").arg(path)
                            : QStringLiteral(
                                  "unknown field %1; a numeric field such as "
                                  "uncertainty.percent or disturbance.amplitude (slidingarm schema "
                                  "lists them)")
                                  .arg(QString::fromStdString(shownValue(path)));
    *error = optionError(option, spec, why);
    return std::nullopt;
}

std::optional<double> number(const QString& text) {
    bool ok = false;
    const double v = text.toDouble(&ok);
    if (!ok || !std::isfinite(v)) return std::nullopt;
    return v;
}

}  // namespace

void addSweepPlanOptions(QCommandLineParser& p) {
    p.addOption({QStringLiteral("vary"),
                 QStringLiteral("A grid axis: N values of a numeric scenario field from FROM to TO "
                                "(repeat for more axes; the last varies fastest)."),
                 QStringLiteral("FIELD=FROM:TO:N")});
    p.addOption({QStringLiteral("monte-carlo"),
                 QStringLiteral("N random points instead of a grid, uniform within the spreads."),
                 QStringLiteral("N")});
    p.addOption(
        {QStringLiteral("seed"),
         QStringLiteral("The Monte Carlo seed (default 1): the same seed, the same points."),
         QStringLiteral("S")});
    p.addOption({QStringLiteral("spread"),
                 QStringLiteral("A Monte Carlo spread around the scenario's value (repeatable)."),
                 QStringLiteral("FIELD=±X")});
    p.addOption({QStringLiteral("shard"),
                 QStringLiteral("Run only part K of N of the runs (contiguous; merge the parts "
                                "with sweep --merge)."),
                 QStringLiteral("K/N")});
    p.addOption(
        {QStringLiteral("force"), QStringLiteral("Allow a grid of more than 10^6 points.")});
}

std::optional<QString> readSweepPlan(const QCommandLineParser& p, SweepPlan& plan) {
    QString error;
    const bool mc = p.isSet(QStringLiteral("monte-carlo"));
    if (mc == p.isSet(QStringLiteral("vary")))
        return QStringLiteral("give either --vary (a grid) or --monte-carlo with --spread");
    FieldsNamed named;  // a field on two axes, or spread twice: which one counts?
    static const QRegularExpression axisForm(QStringLiteral("^([^=]+)=([^:]+):([^:]+):([^:]+)$"));
    for (const QString& spec : p.values(QStringLiteral("vary"))) {
        const QRegularExpressionMatch m = axisForm.match(spec);
        if (!m.hasMatch()) return optionError("--vary", spec, "must be FIELD=FROM:TO:N");
        const auto f = fieldOf("--vary", spec, m.captured(1).trimmed(), &error);
        if (!f) return error;
        const auto from = number(m.captured(2)), to = number(m.captured(3));
        const auto n = number(m.captured(4));
        if (!from || !to || !n)
            return optionError("--vary", spec, "FROM, TO and N must be numbers");
        if (*n < 1 || *n != std::floor(*n) || *n > 1e9)
            return optionError("--vary", spec, "N must be a whole number of at least 1");
        if (!named.add(f->path))
            return optionError("--vary", spec,
                               QStringLiteral("%1 is varied twice").arg(f->path.c_str()));
        const SweepAxis axis{*f, *from, *to, static_cast<std::size_t>(*n)};
        if (const auto why = axis.refusal())
            return optionError("--vary", spec, QString::fromStdString(*why));
        plan.grid.push_back(axis);
    }
    if (mc) {
        const QString text = p.value(QStringLiteral("monte-carlo"));
        const auto n = number(text);
        if (!n || *n < 1 || *n != std::floor(*n) || *n > 1e9)
            return optionError("--monte-carlo", text, "must be a whole number in [1, 1e9]");
        plan.draws = static_cast<std::size_t>(*n);
        if (p.isSet(QStringLiteral("seed"))) {
            bool ok = false;
            plan.seed = p.value(QStringLiteral("seed")).toULongLong(&ok);
            if (!ok)
                return optionError("--seed", p.value(QStringLiteral("seed")),
                                   "must be a whole number in [0, 2^64)");
        }
        // The half-width with its ± (or +-): "f=+10" or "f=10" would be a guess between
        // a shift, a value and a spread.
        static const QRegularExpression spreadForm(QStringLiteral("^([^=]+)=(±|\\+-)(.+)$"));
        for (const QString& spec : p.values(QStringLiteral("spread"))) {
            const QRegularExpressionMatch m = spreadForm.match(spec);
            if (!m.hasMatch())
                return optionError("--spread", spec, "must be FIELD=±X (or FIELD=+-X)");
            const auto f = fieldOf("--spread", spec, m.captured(1).trimmed(), &error);
            if (!f) return error;
            const QString width = m.captured(3).trimmed();
            const auto x =
                width.startsWith('+') || width.startsWith('-') ? std::nullopt : number(width);
            if (!x || *x < 0) return optionError("--spread", spec, "X must be a number >= 0");
            if (f->info.integer)
                return optionError(
                    "--spread", spec,
                    QStringLiteral("%1 is a whole number and a uniform draw gives fractions; "
                                   "vary it on a grid (--vary)")
                        .arg(f->path.c_str()));
            if (!named.add(f->path))
                return optionError("--spread", spec,
                                   QStringLiteral("%1 is spread twice").arg(f->path.c_str()));
            const double base = f->get(plan.base);
            for (const double v : {base - *x, base + *x})
                if (!f->info.range.contains(v))
                    return optionError(
                        "--spread", spec,
                        QStringLiteral("%1 ± %2 reaches %3, outside the field's range %4")
                            .arg(QString::fromStdString(sa::number(base)),
                                 QString::fromStdString(sa::number(*x)),
                                 QString::fromStdString(sa::number(v)), rangeText(*f)));
            plan.spreads.push_back({*f, *x});
        }
        if (plan.spreads.empty())
            return QStringLiteral("--monte-carlo needs at least one --spread");
    } else if (p.isSet(QStringLiteral("spread")) || p.isSet(QStringLiteral("seed"))) {
        return QStringLiteral("--spread and --seed go with --monte-carlo, not with a --vary grid");
    }
    // The product of the counts, checked before it could overflow.
    double points = 1;
    for (const SweepAxis& a : plan.grid) points *= static_cast<double>(a.count);
    if (!mc && points > static_cast<double>(kMaxSweepPoints) && !p.isSet(QStringLiteral("force")))
        return QStringLiteral(
                   "--vary: the grid has %1 points, more than 10^6; give --force to run it")
            .arg(QString::fromStdString(sa::number(points)));
    if (points * static_cast<double>(plan.controllers.size()) > 1e12)
        return QStringLiteral("--vary: the grid has %1 points, more than any machine can run")
            .arg(QString::fromStdString(sa::number(points)));
    return std::nullopt;
}

std::optional<RunRange> readShard(const QCommandLineParser& p, const SweepPlan& plan,
                                  QString* error) {
    if (!p.isSet(QStringLiteral("shard"))) return RunRange{0, plan.runCount()};
    const QString text = p.value(QStringLiteral("shard"));
    static const QRegularExpression form(QStringLiteral("^([0-9]{1,6})/([0-9]{1,6})$"));
    const QRegularExpressionMatch m = form.match(text);
    const std::size_t k = m.hasMatch() ? m.captured(1).toULong() : 0;
    const std::size_t n = m.hasMatch() ? m.captured(2).toULong() : 0;
    if (k < 1 || n < 1 || k > n) {
        *error = optionError("--shard", text, "must be K/N with 1 <= K <= N");
        return std::nullopt;
    }
    return shardRange(plan.runCount(), k, n);
}

}  // namespace sa::cli
