// Every writer of the app against a full disk and a read-only folder: it reports
// an error naming the file and leaves the file that was there intact, with no
// temporary file left behind. The writers: scenario files (io::saveScenario),
// whole files (io::writeFileAtomically: metrics, comparison tables, plots), the
// run CSV (io::TrajectoryCsvWriter, the window's Export run), chart images.
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>
#include <QWidget>

#include <cstring>
#include <functional>
#include <vector>

#include "TinyDisk.h"
#include "export/RunCsv.h"
#include "io/AtomicFile.h"
#include "io/ScenarioIo.h"
#include "io/StagedFiles.h"
#include "io/TrajectoryCsv.h"
#include "plot/FigureImage.h"

namespace {

using sa::test::TinyDisk;

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QStringList entries(const QString& dir) {
    return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
}

// One writer: writes `name` in `dir`, false and *error on failure.
using Writer = std::function<bool(const QString& path, QString* error)>;

std::vector<sa::Sample> manySamples(std::size_t n) {
    std::vector<sa::Sample> v(n);
    for (std::size_t i = 0; i < n; ++i) {
        v[i].t = 1e-3 * double(i);
        v[i].q = {0.1234567890123 * double(i), -0.987654321 * double(i)};
    }
    return v;
}

struct Named {
    const char* name;  // the file's name
    Writer write;
};

// Each writer with output larger than the tiny disk (256 KiB).
std::vector<Named> writers(QWidget& widget) {
    return {
        {"scenario.json",
         [](const QString& p, QString* e) {
             return sa::io::saveScenario(p, sa::Scenario{}, QString(300'000, 'd'), e);
         }},
        {"metrics.json",
         [](const QString& p, QString* e) {
             return sa::io::writeFileAtomically(p, QByteArray(400'000, 'm'), e);
         }},
        {"trajectory.csv",
         [](const QString& p, QString* e) {
             return sa::ui::writeRunCsv(manySamples(20'000), p, e);
         }},
        {"charts.svg",
         [&widget](const QString& p, QString* e) {
             widget.resize(4000, 4000);
             return sa::ui::writeWidgetImage(widget, p, e);
         }},
    };
}

}  // namespace

class TestWriteFaults : public QObject {
    Q_OBJECT
  private slots:
    void fullDisk() {
        TinyDisk disk(256);
        if (!disk.valid()) QSKIP("mounting a tmpfs needs root");
        QWidget widget;
        for (const Named& w : writers(widget)) {
            const QString path = disk.path() + '/' + w.name;
            {
                QFile f(path);
                QVERIFY(f.open(QIODevice::WriteOnly));
                f.write("earlier\n");
            }
            // Fill what is left so even a small file cannot be written.
            QFile filler(disk.path() + "/filler");
            QVERIFY(filler.open(QIODevice::WriteOnly));
            while (filler.write(QByteArray(4096, 'x')) == 4096 && filler.flush()) {
            }
            filler.close();
            QString error;
            QVERIFY2(!w.write(path, &error),
                     qPrintable(
                         QString("%1 written: %2 bytes").arg(w.name).arg(QFileInfo(path).size())));
            QVERIFY2(error.startsWith(path + ": "), qPrintable(error));
            // The errno of the failed write, not Qt's "Writing canceled by application".
            QVERIFY2(error.contains("No space left on device"), qPrintable(error));
            QCOMPARE(readAll(path), QByteArray("earlier\n"));
            QStringList expected{"filler", w.name};  // and no temporary file
            expected.sort();
            QCOMPARE(entries(disk.path()), expected);
            QVERIFY(QFile::remove(path));
            QVERIFY(QFile::remove(filler.fileName()));
        }
    }

    void readOnlyFolder() {
        TinyDisk disk(1024);
        if (!disk.valid()) QSKIP("mounting a tmpfs needs root");  // root ignores chmod
        QWidget widget;
        const auto ws = writers(widget);
        for (const Named& w : ws) {
            QFile f(disk.path() + '/' + w.name);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("earlier\n");
        }
        QVERIFY(disk.makeReadOnly());
        for (const Named& w : ws) {
            const QString path = disk.path() + '/' + w.name;
            QString error;
            QVERIFY2(!w.write(path, &error), w.name);
            QVERIFY2(error.startsWith(path + ": "), qPrintable(error));
            QCOMPARE(readAll(path), QByteArray("earlier\n"));
        }
        QCOMPARE(entries(disk.path()).size(), qsizetype(ws.size()));
    }

    void folderThatCannotBeMade() {
        QTemporaryDir dir;
        {
            QFile f(dir.filePath("file"));
            QVERIFY(f.open(QIODevice::WriteOnly));
        }
        QWidget widget;
        for (const Named& w : writers(widget)) {
            QString error;
            QVERIFY2(!w.write(dir.filePath("file/sub/") + w.name, &error), w.name);
            QVERIFY2(error.startsWith(dir.filePath("file/sub")), qPrintable(error));
        }
        QCOMPARE(entries(dir.path()), QStringList({"file"}));
    }

    // A missing folder is made: the writers create their parent directories.
    void missingFolderIsMade() {
        QTemporaryDir dir;
        QWidget widget;
        for (const Named& w : writers(widget)) {
            const QString path = dir.filePath(QStringLiteral("a/b/") + w.name);
            QString error;
            QVERIFY2(w.write(path, &error), qPrintable(error));
            QVERIFY(QFileInfo(path).size() > 0);
        }
    }

    // The longest names a folder takes (NAME_MAX, 255 bytes) are written, over an old file
    // of that name too: the temporary name and the old file's backup name fit as well.
    void longestNamesAreWritten() {
        QTemporaryDir dir;
        QWidget widget;
        for (const Named& w : writers(widget)) {
            for (const qsizetype length : {qsizetype(247), qsizetype(250), qsizetype(255)}) {
                const QString name = QString(length - qsizetype(strlen(w.name)), 'n') + w.name;
                const QString path = dir.filePath(name);
                QString error;
                QVERIFY2(w.write(path, &error), qPrintable(error));  // a new file
                QVERIFY2(w.write(path, &error), qPrintable(error));  // over the old one
                QCOMPARE(entries(dir.path()), QStringList{name});    // no temporary left
                QVERIFY(QFile::remove(path));
            }
        }
    }

    // A temporary name is hidden, ends in the XXXXXX mkstemp fills (and the suffix asked
    // for) and fits wherever its target's name fits, cut at a whole character.
    void temporaryNamesFitWhereTheTargetFits() {
        for (const QString& unit :
             {QStringLiteral("n"), QStringLiteral("é"), QStringLiteral("€")}) {
            const qsizetype bytes = unit.toUtf8().size();
            for (qsizetype n = 1; n * bytes <= 255; ++n) {
                const QString name = QString(unit).repeated(n);
                for (const QString& suffix : {QString(), QStringLiteral(".old")}) {
                    const QString t =
                        QFileInfo(sa::io::temporaryTemplate("/tmp/d/" + name, suffix)).fileName();
                    const QByteArray encoded = QFile::encodeName(t);
                    QVERIFY2(encoded.size() <= 255, qPrintable(t));
                    QVERIFY(t.startsWith('.'));
                    QVERIFY(t.endsWith(".XXXXXX" + suffix));
                    // What is kept of the name is a whole start of it.
                    const QString kept = t.mid(1, t.size() - 8 - suffix.size());
                    QVERIFY2(name.startsWith(kept) && !kept.isEmpty(), qPrintable(t));
                    QCOMPARE(QFile::decodeName(encoded), t);
                    if (name.toUtf8().size() + 8 + suffix.size() <= 255) QCOMPARE(kept, name);
                }
            }
        }
        QCOMPARE(sa::io::temporaryTemplate("/tmp/d/a.csv"), "/tmp/d/.a.csv.XXXXXX");
    }

    // A CSV writer that is never committed (a run that failed or was interrupted)
    // leaves nothing: neither a file under the name nor a temporary one.
    void uncommittedCsvLeavesNothing() {
        QTemporaryDir dir;
        const QString path = dir.filePath("trajectory.csv");
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("earlier\n");
        }
        {
            sa::io::TrajectoryCsvWriter w(path);
            QString error;
            QVERIFY2(w.open(&error), qPrintable(error));
            for (const sa::Sample& s : manySamples(10'000)) w.add(s);  // past the 1 MiB flush
        }
        QCOMPARE(entries(dir.path()), QStringList({"trajectory.csv"}));
        QCOMPARE(readAll(path), QByteArray("earlier\n"));
        // commitAs() writes the other name and leaves the old file.
        sa::io::TrajectoryCsvWriter w(path);
        QString error;
        QVERIFY(w.open(&error));
        w.add(sa::Sample{});
        QVERIFY2(w.commitAs(dir.filePath("trajectory.partial.csv"), &error), qPrintable(error));
        QCOMPARE(entries(dir.path()), QStringList({"trajectory.csv", "trajectory.partial.csv"}));
        QCOMPARE(readAll(dir.filePath("trajectory.partial.csv")).count('\n'), 2);
        QCOMPARE(readAll(path), QByteArray("earlier\n"));
    }

    // A file of the old result that the new one lacks goes with the commit, and comes
    // back when the commit fails.
    void aStagedRemovalGoesWithTheCommit() {
        QTemporaryDir dir;
        const auto write = [&](const char* name, const QByteArray& bytes) {
            QFile f(dir.filePath(name));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(bytes);
        };
        write("kept", "old kept\n");
        write("stale", "old stale\n");
        QString error;
        {
            sa::io::StagedFiles files;
            files.remove(dir.filePath("stale"));
            files.remove(dir.filePath("never there"));
            QVERIFY(files.stage(dir.filePath("kept"), "new kept\n", &error));
            QVERIFY2(files.commit(&error), qPrintable(error));
        }
        QCOMPARE(entries(dir.path()), QStringList({"kept"}));
        QCOMPARE(readAll(dir.filePath("kept")), QByteArray("new kept\n"));

        write("stale", "old stale\n");
        QVERIFY(QDir().mkpath(dir.filePath("blocked/inside")));  // a folder takes its name
        {
            sa::io::StagedFiles files;
            QVERIFY(files.stage(dir.filePath("kept"), "newer kept\n", &error));
            files.remove(dir.filePath("stale"));
            QVERIFY(files.stage(dir.filePath("blocked"), "file\n", &error));
            QVERIFY(!files.commit(&error));
        }
        QVERIFY2(error.startsWith(dir.filePath("blocked") + ": "), qPrintable(error));
        QCOMPARE(entries(dir.path()), QStringList({"blocked", "kept", "stale"}));
        QCOMPARE(readAll(dir.filePath("kept")), QByteArray("new kept\n"));
        QCOMPARE(readAll(dir.filePath("stale")), QByteArray("old stale\n"));
    }
};

QTEST_MAIN(TestWriteFaults)
#include "test_write_faults.moc"
