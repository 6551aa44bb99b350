#include "tools/TunePanel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>
#include <mutex>

#include "control/ControllerRegistry.h"
#include "params/Param.h"
#include "plot/FieldWords.h"
#include "plot/Palette.h"
#include "plot/Plot.h"
#include "tools/BackgroundJob.h"
#include "tune/ScenarioSet.h"
#include "tune/Tuner.h"

namespace sa::ui {

namespace {
// The window's budget when the user gives none of their own: about the effort of the
// paper's law with its hand-tuned gains on :paper-sine.
constexpr const char* kDefaultBudget = "chattering<=20,maxTorque<=25";
}  // namespace

// A search of the window: what it tunes, and what the job's thread writes.
struct TunePanel::Search {
    ControllerKind kind{};
    std::vector<Scenario> training;
    TuneSettings settings;
    std::mutex lock;
    std::vector<double> best;    // the best objective after each evaluation (NaN: none ran)
    std::vector<bool> feasible;  // whether that best met the budgets
    bool bestFeasible = false;
    TuneResult result;  // read once the job has finished
};

TunePanel::TunePanel(QWidget* parent) : QWidget(parent), job_(new BackgroundJob(this)) {
    title_ = new QLabel;
    title_->setWordWrap(true);
    objective_ = new QComboBox;
    for (std::string_view o : objectiveNames())
        objective_->addItem(QString::fromUtf8(o.data(), qsizetype(o.size())));
    objective_->setObjectName("tuneObjective");
    budget_ = new QLineEdit(QString::fromLatin1(kDefaultBudget));
    budget_->setObjectName("tuneBudget");
    budget_->setToolTip(
        tr("metric<=limit, comma-separated; metrics: chattering, maxTorque, "
           "torqueEnergy; each must hold on every joint of every training "
           "scenario"));
    budgetError_ = new QLabel;
    training_ = new QLineEdit(
        QString::fromUtf8(kDefaultTrainingSet.data(), qsizetype(kDefaultTrainingSet.size())));
    training_->setObjectName("tuneTraining");
    training_->setToolTip(
        tr("The scenarios the objective is the mean over: the run's "
           "scenario with these fields changed (docs/cli.md, tune --train)"));
    trainingWords_ = new QLabel;
    trainingWords_->setObjectName("tuneTrainingWords");
    trainingWords_->setWordWrap(true);
    const auto sayTraining = [this] {
        trainingWords_->setText(scenarioSetWords(training_->text().toStdString()));
    };
    connect(training_, &QLineEdit::textChanged, this, sayTraining);
    sayTraining();
    trainingError_ = new QLabel;
    for (QLabel* l : {budgetError_, trainingError_}) {
        l->setStyleSheet(colour::textIn(colour::kAlert));
        l->setWordWrap(true);
        l->hide();
    }
    plant_ = new QComboBox;
    plant_->addItems({tr("analytic (fast)"), tr("the run's own")});
    plant_->setObjectName("tunePlant");
    duration_ = new QDoubleSpinBox;
    duration_->setRange(0.5, 60.0);
    duration_->setValue(10.0);
    duration_->setSuffix(tr(" s"));
    duration_->setObjectName("tuneDuration");
    evaluations_ = new QSpinBox;
    evaluations_->setRange(1, 5000);
    evaluations_->setValue(200);
    evaluations_->setObjectName("tuneEvaluations");
    seed_ = new QSpinBox;
    seed_->setRange(1, 1000000);
    seed_->setValue(1);

    auto* form = new QFormLayout;
    form->addRow(tr("Objective"), objective_);
    form->addRow(tr("Budget"), budget_);
    form->addRow(QString(), budgetError_);
    form->addRow(tr("Training set"), training_);
    form->addRow(QString(), trainingWords_);
    form->addRow(QString(), trainingError_);
    form->addRow(tr("Plant"), plant_);
    form->addRow(tr("Each run"), duration_);
    form->addRow(tr("Evaluations"), evaluations_);
    form->addRow(tr("Seed"), seed_);

    start_ = new QPushButton(tr("Start"));
    start_->setObjectName("tuneStart");
    cancel_ = new QPushButton(tr("Cancel"));
    cancel_->setObjectName("tuneCancel");
    cancel_->setEnabled(false);
    apply_ = new QPushButton(tr("Apply as a new run"));
    apply_->setObjectName("tuneApply");
    apply_->setEnabled(false);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(start_);
    buttons->addWidget(cancel_);
    buttons->addStretch();
    buttons->addWidget(apply_);
    status_ = new QLabel;
    status_->setWordWrap(true);

    plot_ =
        makePlot(tr("Convergence: the best point so far"), tr("evaluation"), tr("objective"), this);
    // Within the budgets the best only falls; before any point met them, the best is the
    // least violation, whose objective may be higher or lower: a dashed curve of its own.
    plot_->addSeries(tr("best within the budgets"), QColor(colour::kBlue));
    plot_->addSeries(tr("best, no point within the budgets yet"), QColor(colour::kBlue), true);

    auto* column = new QVBoxLayout(this);
    column->addWidget(title_);
    column->addLayout(form);
    column->addLayout(buttons);
    column->addWidget(status_);
    column->addWidget(plot_->widget(), 1);

    connect(start_, &QPushButton::clicked, this, [this] { start(); });
    connect(cancel_, &QPushButton::clicked, this, &TunePanel::cancel);
    connect(apply_, &QPushButton::clicked, this, [this] {
        if (!tuned_) return;
        const std::string_view law = controllerEntry(tuned_->control.controller.kind).name;
        emit applyRequested(*tuned_,
                            QString::fromUtf8(law.data(), qsizetype(law.size())) + tr(", tuned"));
    });
    connect(job_, &BackgroundJob::progressed, this, &TunePanel::showSearch);
    connect(job_, &BackgroundJob::finished, this, &TunePanel::showSearch);
}

TunePanel::~TunePanel() = default;

void TunePanel::setRun(const Scenario& s, const QString& name) {
    if (running()) return;  // a search keeps its run
    run_ = s;
    runName_ = name;
    const std::string_view law = controllerEntry(s.control.controller.kind).name;
    title_->setText(tr("Tunes the gains of <b>%1</b> (run “%2”) for the objective over the "
                       "training set, under the budget.")
                        .arg(QString::fromUtf8(law.data(), qsizetype(law.size())), name));
}

void TunePanel::showField(QLabel* label, const QString& message) {
    label->setText(message);
    label->setVisible(!message.isEmpty());
}

bool TunePanel::start(QString* error) {
    if (running()) return false;
    const auto refuse = [&](QLabel* at, const QString& m) {
        showField(at, m);
        if (error) *error = m;
        return false;
    };
    showField(budgetError_, {});
    showField(trainingError_, {});
    auto search = std::make_shared<Search>();
    search->kind = run_.control.controller.kind;
    std::string why;
    const auto budgets = parseBudgets(budget_->text().toStdString(), &why);
    if (!budgets) return refuse(budgetError_, tr("Budget: %1").arg(QString::fromStdString(why)));
    Scenario base = run_;
    base.loop.duration = duration_->value();
    if (plant_->currentIndex() == 0) base.plant.kind = PlantKind::Analytic;
    const ControllerKind kinds[] = {search->kind};
    auto training = readScenarioSet(training_->text().toStdString(), base, kinds, &why);
    if (!training)
        return refuse(trainingError_, tr("Training set: %1").arg(QString::fromStdString(why)));
    search->training = std::move(*training);
    parseObjective(objective_->currentText().toStdString(), search->settings.objective);
    search->settings.budgets = *budgets;
    search->settings.evaluations = std::size_t(evaluations_->value());
    search->settings.seed = std::uint64_t(seed_->value());
    search_ = search;
    job_->start([search](const StopToken& stop, const BackgroundJob::Progress& progress) {
        Search& s = *search;
        s.result = tune(
            s.kind, s.training, s.settings,
            [&](const PointEvaluation&, const PointEvaluation& best) {
                std::size_t done = 0;
                {
                    std::lock_guard<std::mutex> hold(s.lock);
                    s.best.push_back(best.status == PointStatus::Ran
                                         ? best.objective
                                         : std::numeric_limits<double>::quiet_NaN());
                    s.bestFeasible = best.feasible(s.settings.budgets);
                    s.feasible.push_back(s.bestFeasible);
                    done = s.best.size();
                }
                progress(done);
            },
            stop);
    });
    tuned_.reset();
    done_ = 0;
    start_->setEnabled(false);
    cancel_->setEnabled(true);
    apply_->setEnabled(false);
    status_->setText(tr("Tuning: the first point is the run's own gains…"));
    return true;
}

void TunePanel::cancel() {
    job_->requestStop();  // the runs stop at their next step; finished() follows
}

bool TunePanel::running() const {
    return job_->running();
}

QString TunePanel::status() const {
    return status_->text();
}

void TunePanel::showSearch() {
    if (!search_) return;
    std::vector<double> best;
    std::vector<bool> met;
    bool feasible = false;
    {
        std::lock_guard<std::mutex> hold(search_->lock);
        best = search_->best;
        met = search_->feasible;
        feasible = search_->bestFeasible;
    }
    done_ = best.size();
    QList<QPointF> within, before, curve;  // curve: every point, for the figures
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i = 0; i < best.size(); ++i) {
        if (!std::isfinite(best[i])) continue;
        const QPointF p(double(i + 1), best[i]);
        (met[i] ? within : before).append(p);
        curve.append(p);
        lo = std::min(lo, best[i]);
        hi = std::max(hi, best[i]);
    }
    if (!curve.isEmpty()) {
        const double pad = hi > lo ? 0.05 * (hi - lo) : std::max(1e-12, 0.05 * std::abs(hi));
        const std::vector<QList<QPointF>> curves{within, before};
        plot_->setFrame(
            curves, {1.0, std::max(2.0, double(search_->settings.evaluations)), lo - pad, hi + pad},
            true);
    }
    const QString objective = objective_->currentText();
    const QString bestText = curve.isEmpty()
                                 ? tr("none ran yet")
                                 : tr("%1 = %2%3")
                                       .arg(objective)
                                       .arg(curve.back().y(), 0, 'g', 4)
                                       .arg(feasible ? tr(", budget met") : tr(", budget not met"));
    if (job_->running()) {
        status_->setText(tr("Evaluation %1 of %2; best %3")
                             .arg(done_)
                             .arg(search_->settings.evaluations)
                             .arg(bestText));
        return;
    }
    const std::shared_ptr<Search> search = std::move(search_);
    start_->setEnabled(true);
    cancel_->setEnabled(false);
    const TuneResult& r = search->result;
    if (r.best) {
        Scenario s = run_;
        applyGains(s, r.box, r.best->gains);
        tuned_ = s;
    }
    apply_->setEnabled(tuned_.has_value());
    status_->setText((r.stopped ? tr("Cancelled after %1 evaluations; best %2.")
                                : tr("Done: %1 evaluations; best %2."))
                         .arg(r.evaluations.size())
                         .arg(bestText) +
                     (tuned_ ? tr(" Apply adds it as a run beside the others.") : QString()));
    emit finished();
}

}  // namespace sa::ui
