#include "tools/LessonPanel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "tools/Lessons.h"

namespace sa::ui {

LessonPanel::LessonPanel(QWidget* parent) : QWidget(parent) {
    position_ = new QLabel;
    text_ = new QTextBrowser;
    text_->setOpenLinks(false);
    text_->setMinimumWidth(260);
    auto* again = new QPushButton(tr("Start again"));
    again->setObjectName("lessonAgain");
    previous_ = new QPushButton(tr("Previous"));
    previous_->setObjectName("lessonPrevious");
    next_ = new QPushButton(tr("Next"));
    next_->setObjectName("lessonNext");
    connect(again, &QPushButton::clicked, this, [this] { emit openRequested(index_); });
    connect(previous_, &QPushButton::clicked, this, [this] { emit openRequested(index_ - 1); });
    connect(next_, &QPushButton::clicked, this, [this] { emit openRequested(index_ + 1); });
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(again);
    buttons->addStretch();
    buttons->addWidget(previous_);
    buttons->addWidget(next_);
    auto* column = new QVBoxLayout(this);
    column->addWidget(position_);
    column->addWidget(text_, 1);
    column->addLayout(buttons);
}

void LessonPanel::show(int index) {
    const auto& all = lessons();
    if (index < 0 || index >= int(all.size())) return;
    index_ = index;
    position_->setText(tr("Lesson %1 of %2 · pauses at t = %3 s; Run (Space) goes on")
                           .arg(index + 1)
                           .arg(all.size())
                           .arg(all[std::size_t(index)].timeWindow, 0, 'g', 4));
    position_->setWordWrap(true);
    text_->setHtml(all[std::size_t(index)].text);
    previous_->setEnabled(index > 0);
    next_->setEnabled(index + 1 < int(all.size()));
}

QString LessonPanel::text() const {
    return text_->toPlainText();
}

}  // namespace sa::ui
