#include "Timeline.h"

#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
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
    values_->hide();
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
    grid->addWidget(values_, 1, 0, 1, 4);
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
    values_->setVisible(cursor_);
    const QSignalBlocker block(slider_);
    if (cursor_) {
        slider_->setValue(int(std::round((t - t0_) / dt_)));
        time_->setText(tr("cursor %1 s").arg(t, 0, 'f', 3));
    } else {
        slider_->setValue(slider_->maximum());
        time_->setText(tr("live"));
    }
}

void Timeline::setValues(const QString& html) {
    values_->setText(html);
}

QString Timeline::values() const {
    return values_->text();
}

}  // namespace sa::ui
