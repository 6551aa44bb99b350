#include "window/SteadyWidth.h"

#include <QEvent>
#include <QToolButton>
#include <algorithm>

namespace sa::ui {

SteadyWidth::SteadyWidth(QToolButton* button, QStringList labels)
    : QObject(button), button_(button), labels_(std::move(labels)) {
    button_->installEventFilter(this);
    fit();
}

bool SteadyWidth::eventFilter(QObject* watched, QEvent* e) {
    if (watched == button_ && (e->type() == QEvent::FontChange ||
                               e->type() == QEvent::StyleChange || e->type() == QEvent::Polish))
        fit();
    return false;
}

void SteadyWidth::fit() {
    // The button's own size hint for each label, then its label back as it was.
    const QString shown = button_->text();
    int widest = 0;
    for (const QString& label : labels_) {
        button_->setText(label);
        widest = std::max(widest, button_->sizeHint().width());
    }
    button_->setText(shown);
    button_->setMinimumWidth(widest);
}

}  // namespace sa::ui
