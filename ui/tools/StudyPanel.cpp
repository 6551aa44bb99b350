#include "tools/StudyPanel.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "plot/Palette.h"
#include "plot/Plot.h"
#include "runs/RunList.h"

namespace sa::ui {

namespace {

enum Column { kLaw, kPlace, kMedian, kHeld, kStressPlace, kAdd, kColumns };

// The y axis as front.svg names it: the study's objective and its unit.
QString objectiveLabel(const QString& objective) {
    if (objective == QLatin1String("steadyRms")) return StudyPanel::tr("steady RMS error (rad)");
    if (objective == QLatin1String("iae")) return StudyPanel::tr("IAE (rad·s)");
    if (objective == QLatin1String("itae")) return StudyPanel::tr("ITAE (rad·s²)");
    return StudyPanel::tr("RMS error (rad)");
}

QString figure(double v) {
    return std::isfinite(v) ? QString::number(v, 'g', 4) : StudyPanel::tr("none");
}

// A front drawn as one curve: its points joined in rising chattering, each with a small
// diamond around it (a law whose front is one point shows too), a larger one on the common
// front. dx, dy: the diamond's half-size in the axes' units.
QList<QPointF> frontCurve(std::vector<StudyFrontPoint> points, double dx, double dy) {
    std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
        return a.chattering < b.chattering ||
               (a.chattering == b.chattering && a.objective < b.objective);
    });
    QList<QPointF> curve;
    for (const StudyFrontPoint& p : points) {
        const double k = p.onCommonFront ? 2.0 : 1.0;
        const QPointF c(p.chattering, p.objective);
        curve << c << c + QPointF(k * dx, 0) << c + QPointF(0, k * dy) << c - QPointF(k * dx, 0)
              << c - QPointF(0, k * dy) << c + QPointF(k * dx, 0) << c;
    }
    return curve;
}

}  // namespace

StudyPanel::StudyPanel(AddRun addRun, QWidget* parent)
    : QWidget(parent), addRun_(std::move(addRun)) {
    auto* open = new QPushButton(tr("Open study…"));
    open->setObjectName("studyOpen");
    open->setToolTip(tr("A folder `slidingarm study` wrote (its study.json finished)"));
    connect(open, &QPushButton::clicked, this, &StudyPanel::chooseStudy);
    title_ = new QLabel(tr("No study open."));
    title_->setWordWrap(true);
    title_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* top = new QHBoxLayout;
    top->addWidget(open);
    top->addWidget(title_, 1);

    message_ = new QLabel;
    message_->setObjectName("studyMessage");
    message_->setStyleSheet(colour::textIn(colour::kAlert));
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    message_->hide();

    verdict_ = new QTextBrowser;
    verdict_->setObjectName("studyVerdict");
    verdict_->setOpenLinks(false);

    ranking_ = new QTableWidget(0, kColumns);
    ranking_->setObjectName("studyRanking");
    ranking_->setHorizontalHeaderLabels({tr("law"), tr("place"), tr("median objective"),
                                         tr("budget held"), tr("stress place"), QString()});
    ranking_->horizontalHeaderItem(kMedian)->setToolTip(
        tr("Median objective over the validation runs (scenarios × seeds)"));
    ranking_->horizontalHeaderItem(kHeld)->setToolTip(
        tr("Validation runs on which the budget held on both joints"));
    ranking_->horizontalHeaderItem(kPlace)->setToolTip(
        tr("1 + the laws significantly below it on validation: laws no test separates share "
           "a place"));
    ranking_->verticalHeader()->hide();
    ranking_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    ranking_->setSelectionMode(QAbstractItemView::NoSelection);
    ranking_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);

    auto* chart = new QWidget;
    plotBox_ = new QVBoxLayout(chart);
    plotBox_->setContentsMargins(0, 0, 0, 0);
    plot_ = makePlot(tr("Front"), tr("chattering (N·m/s)"), objectiveLabel({}), chart);
    plotBox_->addWidget(plot_->widget());

    auto* split = new QSplitter(Qt::Vertical);
    split->setChildrenCollapsible(false);
    split->addWidget(verdict_);
    split->addWidget(ranking_);
    split->addWidget(chart);
    split->setStretchFactor(0, 2);
    split->setStretchFactor(1, 2);
    split->setStretchFactor(2, 5);

    auto* box = new QVBoxLayout(this);
    box->addLayout(top);
    box->addWidget(message_);
    box->addWidget(split, 1);
}

StudyPanel::~StudyPanel() = default;

QString StudyPanel::message() const {
    return message_->isHidden() ? QString() : message_->text();
}

bool StudyPanel::openStudy(const QString& dir, QString* error) {
    QString why;
    auto s = readStudyFolder(dir, &why);
    if (!s) {
        message_->setText(tr("Not opened: %1").arg(why));
        message_->show();
        if (error) *error = why;
        return false;
    }
    message_->clear();
    message_->hide();
    study_ = std::move(s);
    showStudy();
    return true;
}

void StudyPanel::chooseStudy() {
    const QString dir = QFileDialog::getExistingDirectory(
        this, tr("Open study"), study_ ? QFileInfo(study_->dir).path() : QString());
    if (!dir.isEmpty()) openStudy(dir);
}

void StudyPanel::showStudy() {
    const StudyFolder& s = *study_;
    title_->setText(tr("<b>%1</b> on %2: objective %3, budget %4")
                        .arg(s.dir.toHtmlEscaped(), s.scenario.toHtmlEscaped(),
                             s.objective.toHtmlEscaped(), s.budget.toHtmlEscaped()));
    verdict_->setMarkdown(s.verdict);
    showRanking();
    showFront();
}

void StudyPanel::showRanking() {
    std::vector<const StudyLaw*> order;
    for (const StudyLaw& l : study_->laws) order.push_back(&l);
    const auto median = [](const StudyLaw* l) {
        return std::isfinite(l->validationMedian) ? l->validationMedian
                                                  : std::numeric_limits<double>::infinity();
    };
    std::stable_sort(order.begin(), order.end(), [&](const StudyLaw* a, const StudyLaw* b) {
        return a->place < b->place || (a->place == b->place && median(a) < median(b));
    });
    ranking_->setRowCount(0);
    ranking_->setRowCount(int(order.size()));
    const auto& palette = RunList::palette();
    for (int row = 0; row < int(order.size()); ++row) {
        const StudyLaw& l = *order[std::size_t(row)];
        const auto cell = [&](int column, const QString& text) {
            auto* item = new QTableWidgetItem(text);
            if (column != kLaw) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            ranking_->setItem(row, column, item);
            return item;
        };
        const std::size_t index = std::size_t(&l - study_->laws.data());
        cell(kLaw, l.name)->setForeground(palette[index % palette.size()]);
        cell(kPlace, QString::number(l.place));
        cell(kMedian, figure(l.validationMedian));
        QTableWidgetItem* held =
            cell(kHeld, tr("%1 of %2").arg(l.validationHeld).arg(l.validationRuns));
        if (l.validationHeld < l.validationRuns) held->setForeground(QColor(colour::kAlert));
        cell(kStressPlace, QString::number(l.stressPlace));
        auto* add = new QPushButton(tr("Add as run"));
        add->setObjectName(QStringLiteral("studyAddRun:") + l.name);
        add->setToolTip(tr("Adds %1 as a run beside the others").arg(l.tunedPath));
        const QString path = l.tunedPath;
        connect(add, &QPushButton::clicked, this, [this, path] {
            if (addRun_) addRun_(path);
        });
        ranking_->setCellWidget(row, kAdd, add);
    }
}

void StudyPanel::showFront() {
    const StudyFolder& s = *study_;
    // A new chart each study: one series per law of this one.
    QWidget* old = plot_->widget();
    plot_.reset();
    delete old;
    plot_ = makePlot(tr("Tracking against chattering on validation, each law's front"),
                     tr("chattering of the applied torque, worse joint (N·m/s)"),
                     objectiveLabel(s.objective), plotBox_->parentWidget());
    plotBox_->addWidget(plot_->widget());

    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const StudyFrontPoint& p : s.front)
        if (p.onFront && std::isfinite(p.chattering) && std::isfinite(p.objective)) {
            x0 = std::min(x0, p.chattering);
            x1 = std::max(x1, p.chattering);
            y0 = std::min(y0, p.objective);
            y1 = std::max(y1, p.objective);
        }
    if (!(x0 <= x1)) x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
    const double padX = x1 > x0 ? 0.06 * (x1 - x0) : std::max(1e-9, 0.1 * std::abs(x1));
    const double padY = y1 > y0 ? 0.06 * (y1 - y0) : std::max(1e-9, 0.1 * std::abs(y1));
    const AxisRanges r{std::max(0.0, x0 - padX), x1 + padX, std::max(0.0, y0 - padY), y1 + padY};
    const double dx = 0.007 * (r.x1 - r.x0), dy = 0.02 * (r.y1 - r.y0);

    const auto& palette = RunList::palette();
    std::vector<QList<QPointF>> curves;
    for (std::size_t i = 0; i < s.laws.size(); ++i) {
        plot_->addSeries(s.laws[i].name, palette[i % palette.size()]);
        std::vector<StudyFrontPoint> points;
        for (const StudyFrontPoint& p : s.front)
            if (p.law == s.laws[i].name && p.onFront) points.push_back(p);
        curves.push_back(frontCurve(std::move(points), dx, dy));
    }
    plot_->setFrame(curves, r, true);
}

}  // namespace sa::ui
