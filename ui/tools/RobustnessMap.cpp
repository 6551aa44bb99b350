#include "tools/RobustnessMap.h"

#include <QBuffer>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <map>

#include "io/ScenarioIo.h"
#include "io/SweepCsv.h"
#include "plot/FieldWords.h"
#include "plot/HeatMapView.h"
#include "tools/BackgroundJob.h"

namespace sa::ui {

namespace {
QString r0Name(const std::vector<SweepAxis>& g) {
    return QString::fromStdString(g[0].field.path);
}
// A sweep in the window is a small one; larger ones belong to `slidingarm sweep`.
constexpr std::size_t kMaxWindowRuns = 20'000;
constexpr std::size_t kJobChunk = 64;  // runs between two progress reports
}  // namespace

// A sweep of the window: its plan, and the figures its runs fill on the job's thread.
struct RobustnessMap::Swept {
    SweepPlan plan;
    std::unique_ptr<SweepFigures> figures;
};

RobustnessMap::RobustnessMap(QWidget* parent)
    : QWidget(parent),
      controller_(new QComboBox),
      metric_(new QComboBox),
      view_(new HeatMapView),
      status_(new QLabel(tr("Open a sweep folder, or sweep the current scenario."))),
      progress_(new QProgressBar),
      cancel_(new QPushButton(tr("Cancel"))),
      job_(new BackgroundJob(this)) {
    for (const FigureMetric& m : figureMetrics())
        metric_->addItem(QString::fromUtf8(m.title), QString::fromUtf8(m.name));
    auto* pick = new QHBoxLayout;
    pick->addWidget(new QLabel(tr("Controller")));
    pick->addWidget(controller_, 1);
    pick->addWidget(new QLabel(tr("Metric")));
    pick->addWidget(metric_, 2);
    auto* run = new QHBoxLayout;
    run->addWidget(progress_, 1);
    run->addWidget(cancel_);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(buildSetup());
    layout->addLayout(pick);
    layout->addWidget(view_, 1);
    layout->addLayout(run);
    layout->addWidget(status_);
    status_->setWordWrap(true);
    progress_->setVisible(false);
    cancel_->setVisible(false);
    connect(controller_, &QComboBox::currentIndexChanged, this, [this] { redraw(); });
    connect(metric_, &QComboBox::currentIndexChanged, this, [this] { redraw(); });
    connect(cancel_, &QPushButton::clicked, this, &RobustnessMap::cancelSweep);
    connect(job_, &BackgroundJob::progressed, this,
            [this] { progress_->setValue(static_cast<int>(job_->done())); });
    connect(job_, &BackgroundJob::finished, this, &RobustnessMap::sweepEnded);
    view_->onClick = [this](std::size_t cell) {
        if (scenarioOfCell(cell)) emit runChosen(static_cast<int>(cell));
    };
}

RobustnessMap::~RobustnessMap() = default;

QWidget* RobustnessMap::buildSetup() {
    auto* box = new QWidget;
    auto* grid = new QGridLayout(box);
    grid->setContentsMargins(0, 0, 0, 0);
    const char* defaults[2] = {"uncertainty.percent", "disturbance.amplitude"};
    const double from[2] = {-40, 0}, to[2] = {80, 4};
    const int count[2] = {7, 5};
    for (int i = 0; i < 2; ++i) {
        AxisRow& r = axes_[std::size_t(i)];
        r.field = new QComboBox;
        // Each field in the tables' words, its path (what `sweep --vary` takes) as its data
        // and tooltip, and beside the words where two fields' words are alike.
        std::vector<std::pair<QString, QString>> items;  // (words, path)
        std::map<QString, int> alike;
        for (const std::string& p : scenarioFieldPaths())
            if (const auto f = findScenarioField(p); f && !f->flag) {
                items.emplace_back(fieldWords(p), QString::fromStdString(p));
                ++alike[items.back().first];
            }
        for (const auto& [words, path] : items) {
            r.field->addItem(alike[words] > 1 ? words + " (" + path + ")" : words, path);
            r.field->setItemData(r.field->count() - 1, path, Qt::ToolTipRole);
        }
        r.field->setCurrentIndex(r.field->findData(QString::fromUtf8(defaults[i])));
        r.field->setObjectName(QStringLiteral("sweepField%1").arg(i + 1));
        r.from = new QDoubleSpinBox;
        r.to = new QDoubleSpinBox;
        for (QDoubleSpinBox* b : {r.from, r.to}) {
            b->setDecimals(4);
            b->setRange(-1e6, 1e6);  // the field's own range is checked on Sweep
        }
        r.from->setValue(from[i]);
        r.to->setValue(to[i]);
        r.count = new QSpinBox;
        r.count->setRange(2, 101);
        r.count->setValue(count[i]);
        grid->addWidget(new QLabel(i == 0 ? tr("x") : tr("y")), i, 0);
        grid->addWidget(r.field, i, 1);
        grid->addWidget(r.from, i, 2);
        grid->addWidget(r.to, i, 3);
        grid->addWidget(r.count, i, 4);
    }
    auto* sweep = new QPushButton(tr("Sweep this scenario"));
    sweep->setObjectName(QStringLiteral("sweep"));
    auto* open = new QPushButton(tr("Open sweep folder…"));
    grid->addWidget(sweep, 0, 5);
    grid->addWidget(open, 1, 5);
    grid->setColumnStretch(1, 1);
    connect(sweep, &QPushButton::clicked, this, [this] {
        QString error;
        const std::vector<SweepAxis> g = requestedGrid(&error);
        if (g.empty() || !currentScenario || !startSweep(currentScenario(), g, &error))
            status_->setText(error.isEmpty() ? tr("No scenario to sweep") : error);
    });
    connect(open, &QPushButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Open a sweep folder"));
        QString error;
        if (!dir.isEmpty() && !openDirectory(dir, &error)) status_->setText(error);
    });
    return box;
}

std::vector<SweepAxis> RobustnessMap::requestedGrid(QString* error) const {
    std::vector<SweepAxis> grid;
    for (const AxisRow& r : axes_) {
        const std::optional<ScenarioField> f =
            findScenarioField(r.field->currentData().toString().toStdString());
        if (!f) {
            *error = tr("unknown field %1").arg(r.field->currentText());
            return {};
        }
        grid.push_back({*f, r.from->value(), r.to->value(), std::size_t(r.count->value())});
    }
    if (grid[0].field.path == grid[1].field.path) {
        *error = tr("x and y vary the same field %1").arg(r0Name(grid));
        return {};
    }
    return grid;
}

bool RobustnessMap::openDirectory(const QString& dir, QString* error) {
    QFile json(QDir(dir).filePath(QStringLiteral("sweep.json")));
    QFile csv(QDir(dir).filePath(QStringLiteral("sweep.csv")));
    if (!json.open(QIODevice::ReadOnly) || !csv.open(QIODevice::ReadOnly)) {
        *error = dir + tr(": needs sweep.json and sweep.csv (made by slidingarm sweep)");
        return false;
    }
    const QJsonObject meta = QJsonDocument::fromJson(json.readAll()).object();
    std::vector<SweepAxis> grid;
    for (const QJsonValue& v : meta.value("grid").toArray()) {
        const QJsonObject a = v.toObject();
        std::optional<ScenarioField> f =
            findScenarioField(a.value("field").toString().toStdString());
        if (!f) {
            *error = dir + tr("/sweep.json: an unknown field %1").arg(a.value("field").toString());
            return false;
        }
        grid.push_back({*f, a.value("from").toDouble(), a.value("to").toDouble(),
                        static_cast<std::size_t>(a.value("count").toDouble())});
    }
    try {
        const io::ScenarioFile base = io::parseScenario(
            QJsonDocument(meta.value("scenario").toObject()).toJson(), dir + "/sweep.json");
        return showSweep(csv.readAll(), base.scenario, std::move(grid), error);
    } catch (const std::exception& e) {
        *error = QString::fromUtf8(e.what());
        return false;
    }
}

namespace {
std::vector<std::size_t> countsOf(const std::vector<SweepAxis>& grid) {
    std::vector<std::size_t> counts;
    for (const SweepAxis& a : grid) counts.push_back(a.count);
    return counts;
}
}  // namespace

bool RobustnessMap::drawable(const std::vector<SweepAxis>& grid, QString* error) {
    std::size_t drawn = 0;
    for (const SweepAxis& a : grid) drawn += a.count > 1;
    if (drawn == 2) return true;
    *error = tr("the map needs a grid with two varied fields of more than one value "
                "(this sweep has %1)")
                 .arg(drawn);
    return false;
}

bool RobustnessMap::showSweep(const QByteArray& csv, const Scenario& base,
                              std::vector<SweepAxis> grid, QString* error) {
    if (!drawable(grid, error)) return false;
    QByteArray bytes = csv;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::ReadOnly);
    io::SweepCsvReader reader;
    if (!reader.start(buffer, error)) return false;
    auto figures = std::make_unique<SweepFigures>(reader.variedPaths(), countsOf(grid));
    std::vector<ControllerKind> seen;
    io::SweepRow row;
    while (reader.next(row, error)) {
        figures->add(row);
        if (std::find(seen.begin(), seen.end(), row.controller) == seen.end())
            seen.push_back(row.controller);
    }
    if (!error->isEmpty()) return false;
    showFigures(std::move(figures), seen, base, std::move(grid));
    csv_ = csv;
    return true;
}

void RobustnessMap::showFigures(std::unique_ptr<SweepFigures> figures,
                                const std::vector<ControllerKind>& seen, const Scenario& base,
                                std::vector<SweepAxis> grid) {
    csv_.clear();
    base_ = base;
    grid_ = std::move(grid);
    figures_ = std::move(figures);
    const QSignalBlocker block(controller_);
    controller_->clear();
    for (const ControllerKind k : seen)
        controller_->addItem(QString::fromUtf8(toString(k).data()), static_cast<int>(k));
    status_->setText(tr("Hover a cell for its values; click one to add it as a run."));
    redraw();
}

void RobustnessMap::setSelection(ControllerKind k, std::size_t metric) {
    controller_->setCurrentIndex(controller_->findData(static_cast<int>(k)));
    metric_->setCurrentIndex(static_cast<int>(metric));
    redraw();
}

void RobustnessMap::redraw() {
    if (!figures_ || controller_->currentIndex() < 0) return;
    const auto k = static_cast<ControllerKind>(controller_->currentData().toInt());
    const auto m = static_cast<std::size_t>(std::max(0, metric_->currentIndex()));
    // One colour scale over every controller's map of the metric, as in the figures.
    std::vector<HeatMapData> maps;
    for (int i = 0; i < controller_->count(); ++i)
        maps.push_back(
            figures_->heatMap(static_cast<ControllerKind>(controller_->itemData(i).toInt()), m));
    std::vector<const HeatMapData*> all;
    for (const HeatMapData& d : maps) all.push_back(&d);
    view_->setData(figures_->heatMap(k, m), ColourScale::over(all));
}

std::optional<Scenario> RobustnessMap::scenarioOfCell(std::size_t cell) const {
    const HeatMapData& d = view_->data();
    if (!figures_ || d.x.empty() || cell >= d.kind.size()) return std::nullopt;
    SweepPlan plan;
    plan.base = base_;
    plan.grid = grid_;
    // The varied values in the plan's order: the two drawn axes from the cell, any
    // other axis at its one value; then the scenario exactly as the sweep made it.
    const std::size_t ix = cell % d.x.size(), iy = cell / d.x.size();
    // The first axis of several values is drawn across, the second up (SweepFigures).
    std::vector<double> v;
    bool across = true;
    for (const SweepAxis& a : grid_) {
        v.push_back(a.count < 2 ? a.value(0) : across ? d.x[ix] : d.y[iy]);
        if (a.count >= 2) across = false;
    }
    return plan.scenarioWith(v, static_cast<ControllerKind>(controller_->currentData().toInt()));
}

QString RobustnessMap::nameOfCell(std::size_t cell) const {
    const HeatMapData& d = view_->data();
    if (d.x.empty() || cell >= d.kind.size()) return {};
    const std::size_t ix = cell % d.x.size(), iy = cell / d.x.size();
    // Each drawn axis as a run's name says a setting: its symbol (else its label), the
    // value to four digits with "−" and the unit: "sta, Δ = 20 %, A = 2".
    QStringList said;
    const double values[] = {d.x[ix], d.y[iy]};
    for (const SweepAxis& a : grid_) {
        if (a.count < 2) continue;
        if (said.size() == 2) return {};
        const ParamInfo& in = a.field.info;
        const std::string_view name = !in.symbol.empty()  ? in.symbol
                                      : !in.label.empty() ? in.label
                                                          : std::string_view(a.field.path);
        QString v = QString::number(values[said.size()], 'g', 4).replace('-', QChar(0x2212));
        if (!in.unit.empty())
            v += ' ' + QString::fromUtf8(in.unit.data(), qsizetype(in.unit.size()));
        said << QString::fromUtf8(name.data(), qsizetype(name.size())) + " = " + v;
    }
    if (said.size() != 2) return {};
    return controller_->currentText() + ", " + said.join(", ");
}

bool RobustnessMap::startSweep(const Scenario& base, const std::vector<SweepAxis>& grid,
                               QString* error) {
    std::size_t points = 1;
    for (const SweepAxis& a : grid) {
        if (const auto why = a.refusal()) {  // the rule `sweep --vary` refuses by
            *error = QString::fromStdString(*why);
            return false;
        }
        points *= a.count;
    }
    auto swept = std::make_shared<Swept>();
    swept->plan.base = base;
    swept->plan.grid = grid;
    swept->plan.controllers.assign(allControllers().begin(), allControllers().end());
    const std::size_t runs = swept->plan.runCount();
    if (runs > kMaxWindowRuns) {
        *error = tr("%1 runs: the window sweeps at most %2; use slidingarm sweep")
                     .arg(runs)
                     .arg(kMaxWindowRuns);
        return false;
    }
    cancelSweep();
    swept->figures = std::make_unique<SweepFigures>(swept->plan.variedPaths(), countsOf(grid));
    swept_ = swept;
    job_->start([swept, runs](const StopToken& stop, const BackgroundJob::Progress& progress) {
        std::size_t done = 0;
        runSweep(
            swept->plan, 0, runs, 0, stop,
            [&](std::span<const SweepRun> chunk) {
                for (const SweepRun& r : chunk)
                    for (const int joint : {1, 2}) swept->figures->add(io::sweepRow(r, joint));
                progress(done += chunk.size());
            },
            kJobChunk);
    });
    progress_->setRange(0, static_cast<int>(runs));
    progress_->setValue(0);
    progress_->setVisible(true);
    cancel_->setVisible(true);
    status_->setText(tr("Sweeping %1 runs…").arg(runs));
    return true;
}

bool RobustnessMap::sweeping() const {
    return job_->running();
}

void RobustnessMap::cancelSweep() {
    if (!job_->running()) return;
    const std::size_t done = job_->done(), runs = swept_->plan.runCount();
    job_->stopAndWait();  // the runs stop at their next step
    swept_.reset();
    progress_->setVisible(false);
    cancel_->setVisible(false);
    status_->setText(tr("Sweep cancelled after %1 of %2 runs.").arg(done).arg(runs));
}

void RobustnessMap::sweepEnded() {
    const std::shared_ptr<Swept> swept = std::move(swept_);
    progress_->setVisible(false);
    cancel_->setVisible(false);
    QString error;
    const SweepPlan& plan = swept->plan;
    if (drawable(plan.grid, &error))
        showFigures(std::move(swept->figures), plan.controllers, plan.base, plan.grid);
    else
        status_->setText(error);
    emit sweepFinished();
}

}  // namespace sa::ui
