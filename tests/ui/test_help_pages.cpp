// Help > Keyboard shortcuts lists the window's own actions, so it cannot go stale; the
// user guide is docs/window.md as built in, without its figures.
#include <QApplication>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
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
        QFile docs(QStringLiteral(SLIDINGARM_SOURCE_DIR "/docs/guide.md"));
        QVERIFY(docs.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(docs.readAll());
        QVERIFY(guide.startsWith("## Using slidingarm"));
        QVERIFY(!guide.contains("\n!["));
        QCOMPARE(guide.count('\n') + text.count("\n!["), text.count('\n'));
    }

    // The guide is for a lecturer and a student: none of the developers' words (the
    // program's classes, files, settings store, test names or environment variables).
    void theGuideSpeaksToUsers() {
        const QString guide = userGuideMarkdown();
        QVERIFY(guide.size() > 2000);
        const QRegularExpression developer(
            "QSettings|Q[A-Z][a-z]+[A-Z]|QT_|::|\\.cpp|\\.h\\b|core/|ui/|test_|"
            "\\b[A-Z][a-z]+[A-Z][a-z]+[A-Za-z]*\\b|`[a-z]+\\.[a-z]+`|--[a-z]");
        const QRegularExpressionMatch m = developer.match(guide);
        QVERIFY2(!m.hasMatch(), qPrintable("the guide says '" + m.captured(0) + "'"));
        // What a newcomer needs first.
        for (const char* said : {"Space", "Reset", "Lessons", "Presentation mode", "Runs"})
            QVERIFY2(guide.contains(QString::fromUtf8(said)), said);
    }
};

QTEST_MAIN(TestHelpPages)
#include "test_help_pages.moc"
