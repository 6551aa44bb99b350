// Help > Keyboard shortcuts lists the window's own actions, so it cannot go stale; the
// user guide is docs/window.md as built in, without its figures.
#include <QApplication>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QTest>

#include <functional>
#include <map>

#include "tools/HelpPages.h"
#include "window/MainWindow.h"

using namespace sa::ui;

class TestHelpPages : public QObject {
    Q_OBJECT
  private slots:
    void shortcutsComeFromTheActions() {
        MainWindow w(false);
        std::map<QString, QString> rows;
        for (const auto& [action, keys] : shortcutRows(w)) rows[action] = keys;
        QCOMPARE(rows["Simulation > Reset"],
                 QKeySequence(QStringLiteral("Ctrl+R")).toString(QKeySequence::NativeText));
        QVERIFY2(rows["View > Presentation mode"].contains("F11"),
                 qPrintable(rows["View > Presentation mode"]));
        QVERIFY(rows.count("File > Open scenario"));
        // Every action with a shortcut in every menu is listed, none without one.
        int withKeys = 0;
        std::function<void(const QMenu&)> count = [&](const QMenu& m) {
            for (QAction* a : m.actions()) {
                if (a->menu())
                    count(*a->menu());
                else
                    withKeys += !a->shortcuts().isEmpty();
            }
        };
        for (QAction* a : w.menuBar()->actions())
            if (a->menu()) count(*a->menu());
        QCOMPARE(int(rows.size()), withKeys);
        QVERIFY(withKeys >= 8);
    }
    void theGuideIsTheDocsPage() {
        const QString guide = userGuideMarkdown();
        QFile docs(QStringLiteral(SLIDINGARM_SOURCE_DIR "/docs/window.md"));
        QVERIFY(docs.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(docs.readAll());
        QVERIFY(guide.startsWith("## The window"));
        QVERIFY(!guide.contains("\n!["));
        QVERIFY(text.contains("\n!["));  // the docs page has figures; the guide drops them
        QCOMPARE(guide.count('\n') + text.count("\n!["), text.count('\n'));
    }
};

QTEST_MAIN(TestHelpPages)
#include "test_help_pages.moc"
