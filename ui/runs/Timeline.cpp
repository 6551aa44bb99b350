#include "runs/Timeline.h"

#include <QFontMetrics>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSlider>
#include <algorithm>
#include <cmath>
#include <limits>

namespace sa::ui {

Timeline::Timeline(QWidget* parent) : QWidget(parent) {
    slider_ = new QSlider(Qt::Horizontal);
    slider_->setObjectName("timeline");
    slider_->setRange(0, 0);
    slider_->setToolTip(tr("The recorded history: drag to look back (pauses)"));
    time_ = new QLabel;
    time_->setMinimumWidth(110);
    values_ = new QLabel;
    values_->setTextFormat(Qt::RichText);
    values_->setWordWrap(false);
    values_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    // Its lines are elided to the charts' width and at most kShownLines show at once (the
    // rest scroll): the readout never makes the window wider or taller.
    valuesArea_ = new QScrollArea;
    valuesArea_->setFrameShape(QFrame::NoFrame);
    valuesArea_->setWidget(values_);
    valuesArea_->setWidgetResizable(true);
    valuesArea_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    valuesArea_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    valuesArea_->hide();
    branch_ = new QPushButton(tr("Branch here"));
    branch_->setObjectName("branchHere");
    branch_->setToolTip(
        tr("A new run from the selected run's exact state at the cursor; "
           "change its settings, then Run"));
    branch_->setEnabled(false);
    live_ = new QPushButton(tr("Live"));
    live_->setToolTip(tr("Back to the latest time"));
    live_->setEnabled(false);
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(4, 0, 4, 0);
    grid->addWidget(time_, 0, 0);
    grid->addWidget(slider_, 0, 1);
    grid->addWidget(branch_, 0, 2);
    grid->addWidget(live_, 0, 3);
    grid->addWidget(valuesArea_, 1, 0, 1, 4);
    grid->setColumnStretch(1, 1);
    connect(slider_, &QSlider::valueChanged, this, [this](int v) {
        if (slider_->isSliderDown() || slider_->hasFocus()) emit scrubbed(timeOf(v));
    });
    connect(slider_, &QSlider::sliderPressed, this,
            [this] { emit scrubbed(timeOf(slider_->value())); });
    connect(branch_, &QPushButton::clicked, this, &Timeline::branchRequested);
    connect(live_, &QPushButton::clicked, this, &Timeline::liveRequested);
    showCursor(std::numeric_limits<double>::quiet_NaN());
}

double Timeline::timeOf(int value) const {
    return t0_ + value * dt_;
}

void Timeline::setSpan(double t0, double t1, double dt) {
    t0_ = t0;
    dt_ = dt > 0 ? dt : 1e-3;
    const QSignalBlocker block(slider_);
    const int n = int(std::max(0.0, std::round((t1 - t0) / dt_)));
    slider_->setRange(0, n);
    if (!cursor_) slider_->setValue(n);
}

void Timeline::showCursor(double t) {
    cursor_ = std::isfinite(t);
    branch_->setEnabled(cursor_);
    live_->setEnabled(cursor_);
    valuesArea_->setVisible(cursor_);
    const QSignalBlocker block(slider_);
    if (cursor_) {
        slider_->setValue(int(std::round((t - t0_) / dt_)));
        time_->setText(tr("cursor %1 s").arg(t, 0, 'f', 3));
    } else {
        slider_->setValue(slider_->maximum());
        time_->setText(tr("live"));
    }
}

void Timeline::setValues(std::vector<CursorLine> lines) {
    lines_ = std::move(lines);
    showValues();
}

// Each line elided to the label's width (the whole of it in the tooltip): a long name or
// eight runs never widen the window.
void Timeline::showValues() {
    const QFontMetrics plain(values_->font());
    QFont boldFont = values_->font();
    boldFont.setBold(true);
    const QFontMetrics bold(boldFont);
    const int n = int(lines_.size());
    const bool scrolls = n > kShownLines;
    valuesArea_->setVerticalScrollBarPolicy(scrolls ? Qt::ScrollBarAlwaysOn
                                                    : Qt::ScrollBarAlwaysOff);
    valuesArea_->setFixedHeight(std::max(1, std::min(n, kShownLines)) * plain.lineSpacing() +
                                2 * values_->margin() + 2);
    int width = valuesArea_->width() - 2 * values_->margin() - 2;
    if (scrolls) width -= valuesArea_->verticalScrollBar()->sizeHint().width();
    QString html, tip;
    for (const CursorLine& l : lines_) {
        const QString head = QStringLiteral("■ %1 ").arg(l.name);
        const int room =
            std::max(0, width - bold.horizontalAdvance(head) - plain.averageCharWidth());
        if (!html.isEmpty()) html += QStringLiteral("<br>");
        html += QStringLiteral("<span style='color:%1'>■ <b>%2</b></span> %3")
                    .arg(l.colour.name(), l.name.toHtmlEscaped(),
                         plain.elidedText(l.values, Qt::ElideRight, room).toHtmlEscaped());
        tip += head + l.values + '\n';
    }
    values_->setText(html);
    values_->setToolTip(tip.trimmed());
}

void Timeline::resizeEvent(QResizeEvent* e) {
    QWidget::resizeEvent(e);
    if (!lines_.empty()) showValues();
}

QString Timeline::values() const {
    return values_->text();
}

QString Timeline::fullValues() const {
    return values_->toolTip();
}

}  // namespace sa::ui
