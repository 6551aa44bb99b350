#include "window/StatusLine.h"

#include <QEvent>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QLabel>
#include <QStatusBar>

namespace sa::ui {

StatusLine::StatusLine(QStatusBar& bar) : QWidget(&bar) {
    label_ = new QLabel;
    label_->setObjectName("statusMessage");
    // The message never widens the window: it takes the room the readouts leave.
    label_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    label_->setTextFormat(Qt::PlainText);
    label_->installEventFilter(this);  // cut again at each width (readouts change theirs)
    layout_ = new QHBoxLayout(this);
    layout_->setContentsMargins(0, 0, 0, 0);
    layout_->setSpacing(12);
    layout_->addWidget(label_, 1);
    bar.addPermanentWidget(this, 1);
    connect(&bar, &QStatusBar::messageChanged, this, &StatusLine::setMessage);
}

void StatusLine::addLeft(QWidget* w) {
    layout_->insertWidget(layout_->indexOf(label_), w);
}

void StatusLine::addReadout(QLabel* readout) {
    readout->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Preferred);
    layout_->addWidget(readout);
}

void StatusLine::setMessage(const QString& m) {
    message_ = m;
    showMessage();
}

void StatusLine::showMessage() {
    const QString shown =
        label_->fontMetrics().elidedText(message_, Qt::ElideRight, label_->contentsRect().width());
    label_->setText(shown);
    label_->setToolTip(shown == message_ ? QString() : message_);
}

bool StatusLine::eventFilter(QObject* watched, QEvent* e) {
    if (watched == label_ && (e->type() == QEvent::Resize || e->type() == QEvent::FontChange))
        showMessage();
    return false;
}

}  // namespace sa::ui
