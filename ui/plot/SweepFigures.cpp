#include "plot/SweepFigures.h"

#include <QApplication>
#include <QDir>
#include <QGridLayout>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <memory>

#include "io/AtomicFile.h"
#include "plot/FieldWords.h"
#include "plot/FigureImage.h"
#include "plot/Palette.h"
#include "plot/Plot.h"
#include "plot/SpecFractionView.h"

namespace sa::ui {

namespace {

constexpr int kPanelWidth = 420, kPanelHeight = 320;
constexpr int kCurveWidth = 960, kCurveHeight = 540;

// One colour per controller on the curves, distinguishable in print.
const QColor kPalette[] = {QColor(colour::kBlue),   QColor(colour::kRed),    QColor(colour::kGreen),
                           QColor(colour::kOrange), QColor(colour::kPurple), QColor(colour::kBrown),
                           QColor(colour::kPink),   QColor(colour::kCyan)};

// Draws w offscreen at its size into stem.png and stem.svg.
bool render(QWidget& w, const QString& stem, QString* error) {
    w.setAttribute(Qt::WA_DontShowOnScreen);
    w.show();
    QCoreApplication::processEvents();
    return writeWidgetImage(w, stem + ".png", error) && writeWidgetImage(w, stem + ".svg", error);
}

}  // namespace

const std::array<FigureMetric, kMetricCount>& figureMetrics() {
    static const std::array<std::string, kMetricCount> titles = [] {
        std::array<std::string, kMetricCount> t;
        for (std::size_t i = 0; i < kMetricCount; ++i) {
            const MetricInfo& m = metricTable()[i];
            t[i] = std::string(m.label) + " (" + std::string(m.unit) + ")";
        }
        return t;
    }();
    static const std::array<FigureMetric, kMetricCount> metrics = [] {
        std::array<FigureMetric, kMetricCount> f{};
        for (std::size_t i = 0; i < kMetricCount; ++i)
            f[i] = {metricTable()[i].name.data(), titles[i].c_str()};
        return f;
    }();
    return metrics;
}

SweepFigures::SweepFigures(std::vector<std::string> varied, std::vector<std::size_t> axisCounts)
    : varied_(std::move(varied)), counts_(std::move(axisCounts)) {
    if (counts_.empty() || counts_.size() != varied_.size()) return;
    std::size_t n = 1;
    for (const std::size_t c : counts_) n = c == 0 || n > kMaxFigurePoints / c ? 0 : n * c;
    points_ = n;
    for (const std::size_t c : counts_) values_.emplace_back(c, 0.0);
}

void SweepFigures::add(const io::SweepRow& row) {
    if (points_ == 0 || row.point >= points_ || row.values.size() != counts_.size()) return;
    std::vector<Cell>& cells = cells_[row.controller];
    if (cells.empty()) cells.resize(points_);
    std::size_t rest = row.point;
    for (std::size_t a = counts_.size(); a-- > 0;) {
        values_[a][rest % counts_[a]] = row.values[a];
        rest /= counts_[a];
    }
    Cell& c = cells[row.point];
    const bool first = row.joint == 1 || c.kind == CellKind::Missing;
    c.kind = !row.runStatus                          ? CellKind::Refused
             : *row.runStatus == RunStatus::Diverged ? CellKind::Diverged
             : *row.runStatus == RunStatus::Finished ? CellKind::Value
                                                     : CellKind::Missing;
    for (std::size_t m = 0; m < figureMetrics().size(); ++m) {
        const std::optional<double> v = metricTable()[m].get(row.metrics);
        c.has[m] = v.has_value() && (first || c.has[m]);
        if (v) c.worst[m] = first ? *v : std::max(c.worst[m], *v);
    }
}

std::vector<std::size_t> SweepFigures::drawnAxes() const {
    std::vector<std::size_t> axes;
    if (points_ == 0) return axes;
    for (std::size_t a = 0; a < counts_.size(); ++a)
        if (counts_[a] > 1) axes.push_back(a);
    return axes;
}

HeatMapData SweepFigures::heatMap(ControllerKind k, std::size_t m) const {
    HeatMapData d;
    const std::vector<std::size_t> axes = drawnAxes();
    const auto it = cells_.find(k);
    if (axes.size() != 2 || it == cells_.end()) return d;
    const std::size_t ax = axes[0], ay = axes[1];
    std::vector<std::size_t> stride(counts_.size(), 1);
    for (std::size_t a = counts_.size() - 1; a-- > 0;) stride[a] = stride[a + 1] * counts_[a + 1];
    d.title = QStringLiteral("%1: %2").arg(QString::fromUtf8(toString(k).data()),
                                           QString::fromUtf8(figureMetrics()[m].title));
    d.xLabel = fieldWords(varied_[ax]);
    d.yLabel = fieldWords(varied_[ay]);
    const MetricInfo& metric = metricTable()[m];
    d.valueLabel = QString::fromUtf8(metric.label.data(), qsizetype(metric.label.size()));
    d.valueUnit = QString::fromUtf8(metric.unit.data(), qsizetype(metric.unit.size()));
    // Values increase along each axis as drawn (a FROM above TO runs backwards): the
    // grid index of drawn position i along an axis of n values.
    const auto gridIndex = [](const std::vector<double>& v) {
        const bool backwards = v.size() > 1 && v.front() > v.back();
        return [backwards, n = v.size()](std::size_t i) { return backwards ? n - 1 - i : i; };
    };
    const auto gx = gridIndex(values_[ax]), gy = gridIndex(values_[ay]);
    for (std::size_t i = 0; i < values_[ax].size(); ++i) d.x.push_back(values_[ax][gx(i)]);
    for (std::size_t i = 0; i < values_[ay].size(); ++i) d.y.push_back(values_[ay][gy(i)]);
    for (std::size_t iy = 0; iy < d.y.size(); ++iy)
        for (std::size_t ix = 0; ix < d.x.size(); ++ix) {
            const Cell& c = it->second[gx(ix) * stride[ax] + gy(iy) * stride[ay]];
            const bool value = c.kind == CellKind::Value && c.has[m];
            d.kind.push_back(value || c.kind != CellKind::Value ? c.kind : CellKind::Missing);
            d.value.push_back(value ? c.worst[m] : 0.0);
        }
    return d;
}

bool SweepFigures::writeMaps(const QString& dir, QString* error) const {
    const auto n = static_cast<int>(cells_.size());
    const int columns = std::min(4, n), rows = (n + columns - 1) / columns;
    for (std::size_t m = 0; m < figureMetrics().size(); ++m) {
        std::vector<HeatMapData> maps;
        for (const auto& [k, cells] : cells_) maps.push_back(heatMap(k, m));
        std::vector<const HeatMapData*> all;
        for (const HeatMapData& d : maps) all.push_back(&d);
        const ColourScale scale = ColourScale::over(all);
        QWidget figure;
        auto* grid = new QGridLayout(&figure);
        grid->setContentsMargins(4, 4, 4, 4);
        int i = 0;
        for (HeatMapData& d : maps) {
            auto* view = new HeatMapView(&figure);
            view->setData(std::move(d), scale);
            grid->addWidget(view, i / columns, i % columns);
            ++i;
        }
        figure.resize(columns * kPanelWidth, rows * kPanelHeight);
        if (!render(figure,
                    QDir(dir).filePath(QStringLiteral("heatmap-") + figureMetrics()[m].name),
                    error))
            return false;
    }
    return true;
}

bool SweepFigures::writeCurves(const QString& dir, QString* error) const {
    const std::size_t a = drawnAxes().front();
    for (std::size_t m = 0; m < figureMetrics().size(); ++m) {
        QWidget holder;
        std::unique_ptr<Plot> plot =
            makePlot(QString::fromUtf8(figureMetrics()[m].title), fieldWords(varied_[a]),
                     QString::fromUtf8(figureMetrics()[m].title), &holder);
        double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
        std::vector<QList<QPointF>> curves;
        int colour = 0;
        for (const auto& [k, cells] : cells_) {
            QList<QPointF> pts;
            std::size_t diverged = 0;
            for (std::size_t i = 0; i < cells.size(); ++i) {
                const Cell& c = cells[i];
                const double x = values_[a][i];
                x0 = std::min(x0, x);
                x1 = std::max(x1, x);
                if (c.kind == CellKind::Diverged) ++diverged;
                if (c.kind != CellKind::Value || !c.has[m]) continue;
                pts.append(QPointF(x, c.worst[m]));
                y0 = std::min(y0, c.worst[m]);
                y1 = std::max(y1, c.worst[m]);
            }
            std::sort(pts.begin(), pts.end(), [](QPointF p, QPointF q) { return p.x() < q.x(); });
            QString name = QString::fromUtf8(toString(k).data());
            if (diverged > 0)
                name += QStringLiteral(" (diverged at %1 of %2)").arg(diverged).arg(cells.size());
            plot->addSeries(name, kPalette[colour++ % std::size(kPalette)]);
            curves.push_back(std::move(pts));
        }
        if (!(y0 <= y1)) y0 = 0, y1 = 1;
        auto* layout = new QVBoxLayout(&holder);
        layout->setContentsMargins(0, 0, 0, 0);
        layout->addWidget(plot->widget());
        holder.resize(kCurveWidth, kCurveHeight);
        holder.setAttribute(Qt::WA_DontShowOnScreen);
        holder.show();
        QCoreApplication::processEvents();  // laid out at full size before the frame
        plot->setFrame(curves, AxisRanges{x0, x1, y0, y1}, true);
        plot->flushChanges();
        if (!render(holder, QDir(dir).filePath(QStringLiteral("curve-") + figureMetrics()[m].name),
                    error))
            return false;
    }
    return true;
}

bool SweepFigures::write(const QString& dir, const std::string& specText,
                         const std::map<ControllerKind, SpecCount>& counts, QString* error) const {
    if (!qobject_cast<QApplication*>(QCoreApplication::instance())) {
        *error = QStringLiteral("the figures need a QApplication");
        return false;
    }
    if (!io::makeDirectory(dir, error)) return false;
    const std::size_t dims = drawnAxes().size();
    if (dims == 2 && !writeMaps(dir, error)) return false;
    if (dims == 1 && !writeCurves(dir, error)) return false;
    if (!specText.empty()) {
        std::vector<SpecFraction> rows;
        for (const auto& [k, c] : counts) {
            SpecFraction f{QString::fromUtf8(toString(k).data()), c.met, c.runs, {}};
            if (c.runs > 0) f.interval = clopperPearson(c.met, c.runs);
            rows.push_back(f);
        }
        SpecFractionView view;
        view.setData(QStringLiteral("Runs meeting %1").arg(QString::fromStdString(specText)),
                     std::move(rows));
        view.resize(760, 120 + 40 * int(counts.size()));
        if (!render(view, QDir(dir).filePath(QStringLiteral("spec-fraction")), error)) return false;
    }
    return true;
}

}  // namespace sa::ui
