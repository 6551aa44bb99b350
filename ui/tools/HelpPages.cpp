#include "tools/HelpPages.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFile>
#include <QHeaderView>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QTableWidget>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace sa::ui {

namespace {

void collect(const QMenu& menu, const QString& path,
             std::vector<std::pair<QString, QString>>& rows) {
    for (QAction* a : menu.actions()) {
        const QString name = path + " > " + QString(a->text()).remove('&').remove(QChar(0x2026));
        if (a->menu() != nullptr) {
            collect(*a->menu(), name, rows);
            continue;
        }
        QStringList keys;
        for (const QKeySequence& k : a->shortcuts()) keys << k.toString(QKeySequence::NativeText);
        if (!keys.isEmpty()) rows.emplace_back(name, keys.join(QStringLiteral(", ")));
    }
}

QDialog* page(QWidget& parent, const QString& title, QWidget* body) {
    auto* d = new QDialog(&parent);
    d->setAttribute(Qt::WA_DeleteOnClose);
    d->setWindowTitle(title);
    auto* layout = new QVBoxLayout(d);
    layout->addWidget(body);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    QObject::connect(buttons, &QDialogButtonBox::rejected, d, &QDialog::close);
    layout->addWidget(buttons);
    return d;
}

}  // namespace

std::vector<std::pair<QString, QString>> shortcutRows(const QWidget& window) {
    std::vector<std::pair<QString, QString>> rows;
    const auto* main = qobject_cast<const QMainWindow*>(&window);
    if (main == nullptr || main->menuBar() == nullptr) return rows;
    for (QAction* a : main->menuBar()->actions())
        if (a->menu() != nullptr) collect(*a->menu(), QString(a->text()).remove('&'), rows);
    return rows;
}

QString userGuideMarkdown() {
    QFile f(QStringLiteral(":/help/guide.md"));
    if (!f.open(QIODevice::ReadOnly)) return {};
    QStringList kept;
    for (const QString& line : QString::fromUtf8(f.readAll()).split('\n'))
        if (!line.startsWith(QStringLiteral("!["))) kept << line;  // the figures live in docs/
    return kept.join('\n');
}

void showShortcuts(QWidget& window) {
    const auto rows = shortcutRows(window);
    auto* table = new QTableWidget(static_cast<int>(rows.size()), 2);
    table->setHorizontalHeaderLabels({QObject::tr("Action"), QObject::tr("Keys")});
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
        table->setItem(i, 0, new QTableWidgetItem(rows[std::size_t(i)].first));
        table->setItem(i, 1, new QTableWidgetItem(rows[std::size_t(i)].second));
    }
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->verticalHeader()->hide();
    table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    table->resizeColumnToContents(1);
    QDialog* d = page(window, QObject::tr("Keyboard shortcuts"), table);
    d->resize(520, 420);
    d->show();
}

void showUserGuide(QWidget& parent) {
    auto* text = new QTextBrowser;
    text->setMarkdown(userGuideMarkdown());
    text->setOpenExternalLinks(true);
    QDialog* d = page(parent, QObject::tr("User guide"), text);
    d->resize(760, 640);
    d->show();
}

}  // namespace sa::ui
