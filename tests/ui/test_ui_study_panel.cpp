// The Study panel: a finished study, made here by `slidingarm study`, shown as its ranking and
// its front; "Add as run" hands the window a law's tuned scenario; shards, folders without
// study.json and damaged files are refused with a message naming the file.
#include <QAction>
#include <QDockWidget>
#include <QFile>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>

#include "RunProgram.h"
#include "WindowTest.h"
#include "io/ScenarioIo.h"
#include "plot/Plot.h"
#include "tools/StudyPanel.h"
#include "window/MainWindow.h"

using namespace sa;
using sa::ui::StudyPanel;

namespace {

// A small study of four laws: seconds on the analytic plant.
QStringList studyArgs(const QString& out) {
    return {"study",
            ":paper-table1",
            "--controllers",
            "smc,ctc,sta,nftsmc-t2",
            "--plant",
            "analytic",
            "--duration",
            "0.5",
            "--objective",
            "rms",
            "--seeds",
            "2",
            "--evals-per-gain",
            "4",
            "--converge",
            "3",
            "--validate",
            "3",
            "--stress",
            "2",
            "--budget",
            "maxTorque<=60,chattering<=80",
            "--fronts",
            "20,40,80,160",
            "--out",
            out};
}

// laws.csv's or front.csv's rows as name → cell, read here on their own.
std::vector<QMap<QString, QString>> rowsOf(const QString& path) {
    const QStringList lines = QString::fromUtf8(readAll(path)).split('\n', Qt::SkipEmptyParts);
    std::vector<QMap<QString, QString>> rows;
    const QStringList header = lines.value(0).split(',');
    for (qsizetype i = 1; i < lines.size(); ++i) {
        const QStringList cells = lines[i].split(',');
        QMap<QString, QString> row;
        for (qsizetype c = 0; c < header.size(); ++c) row[header[c]] = cells.value(c);
        rows.push_back(row);
    }
    return rows;
}

void copyFolder(const QString& from, const QString& to) {
    QDir().mkpath(to + "/tuned");
    for (const QString& name : QDir(from).entryList(QDir::Files))
        QFile::copy(from + "/" + name, to + "/" + name);
    for (const QString& name : QDir(from + "/tuned").entryList(QDir::Files))
        QFile::copy(from + "/tuned/" + name, to + "/tuned/" + name);
}

void writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
}

}  // namespace

class TestStudyPanel : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        test::useTestPaths();
        QVERIFY(tmp_.isValid());
        study_ = tmp_.filePath("study");
        // 4: a law met the budget in none of its searches (sta, here); the study is written.
        const Result r = slidingarm(studyArgs(study_));
        QVERIFY2(r.code == 0 || r.code == 4, qPrintable(r.err));
        QVERIFY(QFile::exists(study_ + "/study.json"));
    }

    void showsEveryLawWithItsPlace() {
        StudyPanel p({});
        QString error;
        QVERIFY2(p.openStudy(study_, &error), qPrintable(error));
        QVERIFY(p.message().isEmpty());
        const auto laws = rowsOf(study_ + "/laws.csv");
        QCOMPARE(laws.size(), std::size_t(4));
        const QTableWidget& t = p.ranking();
        QCOMPARE(t.rowCount(), int(laws.size()));
        for (const auto& law : laws) {
            const auto found = t.findItems(law["controller"], Qt::MatchExactly);
            QCOMPARE(found.size(), qsizetype(1));
            const int row = found[0]->row();
            QCOMPARE(t.item(row, 1)->text(), law["place"]);
            QCOMPARE(t.item(row, 3)->text(),
                     QString("%1 of %2").arg(law["validationBudgetHeld"], law["validationRuns"]));
            QCOMPARE(t.item(row, 4)->text(), law["stressPlace"]);
        }
        // Ranked by place, then median objective.
        for (int row = 1; row < t.rowCount(); ++row) {
            const int a = t.item(row - 1, 1)->text().toInt(), b = t.item(row, 1)->text().toInt();
            QVERIFY(a < b || (a == b && t.item(row - 1, 2)->text().toDouble() <=
                                            t.item(row, 2)->text().toDouble()));
        }
        // The verdict's first lines.
        const QString verdict = p.findChild<QTextBrowser*>("studyVerdict")->toPlainText();
        QVERIFY2(verdict.startsWith("Best on validation"), qPrintable(verdict.left(80)));
        QVERIFY(!verdict.contains("Protocol"));
    }

    void theFrontHasOneSeriesPerLaw() {
        StudyPanel p({});
        QVERIFY(p.openStudy(study_));
        const auto laws = rowsOf(study_ + "/laws.csv");
        QCOMPARE(p.front().seriesCount(), int(laws.size()));
        const auto front = rowsOf(study_ + "/front.csv");
        for (int i = 0; i < int(laws.size()); ++i) {
            const QString law = laws[std::size_t(i)]["controller"];
            const QList<QPointF> drawn = p.front().points(i);
            // A point off the law's front is not drawn, unless it lies where a front point
            // does (two chattering limits can give the same gains).
            QList<QPointF> expected;
            for (const auto& row : front)
                if (row["controller"] == law && row["onFront"] == "yes")
                    expected << QPointF(row["chattering"].toDouble(), row["objective"].toDouble());
            int onFront = 0;
            for (const auto& row : front) {
                if (row["controller"] != law) continue;
                const QPointF pt(row["chattering"].toDouble(), row["objective"].toDouble());
                QVERIFY2(drawn.contains(pt) == expected.contains(pt),
                         qPrintable(law + " at " + row["chatteringLimit"]));
                onFront += row["onFront"] == "yes";
            }
            QVERIFY2(onFront > 0, qPrintable(law));
        }
    }

    void addAsRunHandsOverThatLawsTunedFile() {
        QStringList asked;
        StudyPanel p([&](const QString& path) { asked << path; });
        QVERIFY(p.openStudy(study_));
        auto* add = p.findChild<QPushButton*>("studyAddRun:ctc");
        QVERIFY(add);
        add->click();
        QCOMPARE(asked, QStringList{QDir(study_).absoluteFilePath("tuned/ctc.json")});
        QVERIFY(QFile::exists(asked[0]));
    }

    void aShardIsRefused() {
        const QString shard = tmp_.filePath("shard");
        QStringList args = studyArgs(shard);
        args << "--shard"
             << "1/2";
        const Result r = slidingarm(args);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        StudyPanel p({});
        QVERIFY(p.openStudy(study_));
        QString error;
        QVERIFY(!p.openStudy(shard, &error));
        QVERIFY2(
            error.contains("study.json") && error.contains("shard") && error.contains("--merge"),
            qPrintable(error));
        QVERIFY2(p.message().contains(error), qPrintable(p.message()));
        // The study shown before stays.
        QCOMPARE(p.study()->dir, QDir(study_).absolutePath());
        QCOMPARE(p.ranking().rowCount(), 4);
        QVERIFY(p.openStudy(study_));
        QVERIFY(p.message().isEmpty());
    }

    void aFolderWithoutStudyJsonIsRefused() {
        QTemporaryDir empty;
        StudyPanel p({});
        QString error;
        QVERIFY(!p.openStudy(empty.path(), &error));
        QVERIFY2(
            error.contains(QDir(empty.path()).filePath("study.json")) && error.contains("missing"),
            qPrintable(error));
        QVERIFY(!p.study());
        QVERIFY2(!p.message().isEmpty(), "shown in the panel");
    }

    void aDamagedFileIsNamed() {
        const QString bad = tmp_.filePath("damaged");
        copyFolder(study_, bad);
        const QByteArray laws = readAll(study_ + "/laws.csv"),
                         front = readAll(study_ + "/front.csv");
        StudyPanel p({});
        QString error;
        // Line 3 of laws.csv cut short.
        writeFile(bad + "/laws.csv", laws.left(laws.indexOf('\n', laws.indexOf('\n') + 1) + 20));
        QVERIFY(!p.openStudy(bad, &error));
        QVERIFY2(error.contains("laws.csv: line 3 "), qPrintable(error));
        writeFile(bad + "/laws.csv", laws);
        // A cell of front.csv neither yes nor no.
        writeFile(bad + "/front.csv", QByteArray(front).replace(",yes,", ",maybe,"));
        QVERIFY(!p.openStudy(bad, &error));
        QVERIFY2(error.contains("front.csv: line ") && error.contains("maybe"), qPrintable(error));
        writeFile(bad + "/front.csv", front);
        QVERIFY2(p.openStudy(bad, &error), qPrintable(error));
        // A law without its tuned scenario.
        QVERIFY(QFile::remove(bad + "/tuned/sta.json"));
        QVERIFY(!p.openStudy(bad, &error));
        QVERIFY2(error.contains("tuned/sta.json") && error.contains("missing"), qPrintable(error));
    }

    // Simulation > Study… opens the panel in a dock; Add as run puts the law's tuned
    // scenario beside the window's run.
    void theWindowAddsTheTunedLawAsARun() {
        ui::MainWindow w(false);
        w.useScenario(test::quickScenario());
        QTRY_COMPARE(w.runs().size(), std::size_t(1));
        w.findChild<QAction*>("study")->trigger();
        auto* p = w.findChild<StudyPanel*>();
        QVERIFY(p);
        QVERIFY(qobject_cast<QDockWidget*>(p->parentWidget())->isVisible());
        QVERIFY(p->openStudy(study_));
        p->findChild<QPushButton*>("studyAddRun:nftsmc-t2")->click();
        QTRY_COMPARE(w.runs().size(), std::size_t(2));
        const Scenario tuned = io::loadScenario(study_ + "/tuned/nftsmc-t2.json").scenario;
        QTRY_VERIFY(w.runs().runs()[1].applied == tuned);
        w.findChild<QAction*>("study")->trigger();  // the same panel again
        QCOMPARE(w.findChildren<StudyPanel*>().size(), qsizetype(1));
    }

  private:
    QTemporaryDir tmp_;
    QString study_;
};

QTEST_MAIN(TestStudyPanel)
#include "test_ui_study_panel.moc"
