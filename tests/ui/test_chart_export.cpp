// Charts exported as figures: the size and resolution asked for, in the PNG's pixels and
// pHYs chunk and the SVG's millimetres; each file and charts.json carry the record of what
// made them, whose scenario reads back as the one the run ran; CSVs get theirs beside.
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include "WindowTest.h"
#include "export/ChartExport.h"
#include "export/ChartExportDialog.h"
#include "export/RunCsv.h"
#include "io/ScenarioIo.h"
#include "runs/RunRecord.h"
#include "window/MainWindow.h"

using namespace sa;
using ui::ChartPanel;
using ui::MainWindow;

namespace {

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QJsonObject json(const QByteArray& bytes) {
    return QJsonDocument::fromJson(bytes).object();
}

// A record's run's scenario, read as a scenario file: the io layer's own reader.
QByteArray recordedScenario(const QJsonObject& record) {
    const QJsonObject s = record["runs"].toArray().first().toObject()["scenario"].toObject();
    return io::scenarioToJson(io::parseScenario(QJsonDocument(s).toJson(), "record").scenario);
}

// The SVG's width and height attributes and its <desc>.
struct SvgHead {
    QString width, height, desc;
};
SvgHead svgHead(const QString& path) {
    SvgHead h;
    QXmlStreamReader xml(readAll(path));
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement) continue;
        if (xml.name() == u"svg") {
            h.width = xml.attributes().value("width").toString();
            h.height = xml.attributes().value("height").toString();
        } else if (xml.name() == u"desc") {
            h.desc = xml.readElementText();
        }
    }
    return h;
}

Scenario quickScenario() {
    Scenario s = test::quickScenario();
    s.control.controller.kind = ControllerKind::Smc;
    s.reference.amplitude1 = 0.7;  // not the default: the record must say so
    return s;
}

void runTo(MainWindow& w, double t) {
    test::runTo(w, t);
    w.refreshFrame();  // the charts as exported
}

// The errors chart alone at 3 pixels a layout pixel: 2880 × 1620 at 288 dpi lays out at
// 960 × 540, into dir.
ui::ChartExportOptions errorsAtThreePixels(const QTemporaryDir& dir) {
    ui::ChartExportOptions o;
    o.dir = dir.filePath("figs");
    o.size = {QSize(2880, 1620), 288.0};
    o.charts = {ChartPanel::Errors};
    return o;
}

// The quick scenario run to 7 s (7000 samples), then exported with o.
bool exportAfterSevenSeconds(MainWindow& w, const ui::ChartExportOptions& o, QString* error) {
    w.useScenario(quickScenario());
    runTo(w, 7.0);
    return bool(ui::exportCharts(w.charts(), w.runs(), o, error));
}

}  // namespace

class TestChartExport : public QObject {
    Q_OBJECT
  private slots:
    void everyChartAtTheSizeAndResolutionAsked() {
        MainWindow w(false);
        w.useScenario(quickScenario());
        runTo(w, 1.0);
        QTemporaryDir dir;
        ui::ChartExportOptions o;
        o.dir = dir.filePath("figs");
        o.size = {QSize(1800, 1200), 300.0};
        o.svg = true;
        QString error;
        const std::optional<QStringList> files = ui::exportCharts(w.charts(), w.runs(), o, &error);
        QVERIFY2(files, qPrintable(error));
        // smc has no state of its own: the five charts, PNG and SVG each, then charts.json.
        QCOMPARE(files->size(), 11);
        QCOMPARE(QFileInfo(files->last()).fileName(), "charts.json");
        const QJsonObject record = json(readAll(files->last()));
        QCOMPARE(record["what"].toString(), "charts");
        QCOMPARE(record["files"].toArray().size(), 10);
        const ui::AxisRanges shown = w.charts().plot(ChartPanel::Positions).ranges();
        QCOMPARE(record["timeRange"].toArray().at(0).toDouble(), shown.x0);
        QCOMPARE(record["timeRange"].toArray().at(1).toDouble(), shown.x1);
        const QJsonObject run = record["runs"].toArray().first().toObject();
        QCOMPARE(run["controller"].toString(), "smc");
        QCOMPARE(run["switching"].toString(), "sat");
        QVERIFY(run["gains"].toObject().contains("reaching"));
        QVERIFY(!run["gains"].toObject().contains("nftsmc"));  // only the law's own gains
        QCOMPARE(recordedScenario(record), io::scenarioToJson(w.runs().selected()->applied));
        QCOMPARE(run["timeRange"].toArray().at(1).toDouble(), w.history().samples().back().t);

        for (int c = 0; c < ChartPanel::State; ++c) {
            const QString stem = QDir(o.dir).filePath(ChartPanel::stem(ChartPanel::Chart(c)));
            QVERIFY(files->contains(stem + ".png") && files->contains(stem + ".svg"));
            const QImage png(stem + ".png");
            QCOMPARE(png.size(), QSize(1800, 1200));
            QCOMPARE(png.dotsPerMeterX(), qRound(300 / 0.0254));
            QCOMPARE(png.dotsPerMeterY(), qRound(300 / 0.0254));
            QCOMPARE(png.text("Title"), w.charts().plot(ChartPanel::Chart(c)).title());
            QVERIFY(png.text("Description").contains("smc (sat)"));
            QCOMPARE(json(png.text("slidingarm").toUtf8()), record);
            // Drawn, not blank: the curves and text leave many pixels off white.
            long ink = 0;
            for (int y = 0; y < png.height(); y += 4)
                for (int x = 0; x < png.width(); x += 4)
                    ink += png.pixel(x, y) != qRgb(255, 255, 255);
            QVERIFY2(ink > 2000, qPrintable(QString::number(ink)));

            QVERIFY(QSvgRenderer(stem + ".svg").isValid());
            const SvgHead svg = svgHead(stem + ".svg");
            QCOMPARE(svg.width, "152.4mm");  // 1800 px at 300 dpi = 6 in
            QCOMPARE(svg.height, "101.6mm");
            QCOMPARE(json(svg.desc.section('\n', 1).toUtf8()), record);
        }
    }

    // A figure's curves have as many points as its pixels, not as the window's charts or
    // its layout's width: at 3 pixels a layout pixel, a curve's polyline holds more than
    // two points per layout pixel (the window's decimation, two per two pixels, left
    // corners a few pixels apart; 7 s at 1 kHz are 7000 samples to draw from).
    void curvesHaveThePointsOfTheFiguresPixels() {
        MainWindow w(false);
        QTemporaryDir dir;
        ui::ChartExportOptions o = errorsAtThreePixels(dir);
        o.png = false;
        o.svg = true;
        o.wholeRun = true;
        QString error;
        QVERIFY2(exportAfterSevenSeconds(w, o, &error), qPrintable(error));
        const QString svg = QString::fromUtf8(readAll(QDir(o.dir).filePath("errors.svg")));
        qsizetype most = 0;
        static const QRegularExpression polyline(
            QStringLiteral("<polyline[^>]*points=\"([^\"]*)\""));
        for (auto m = polyline.globalMatch(svg); m.hasNext();)
            most = std::max(most, m.next().captured(1).split(' ', Qt::SkipEmptyParts).size());
        QVERIFY2(most > 2 * 960, qPrintable(QString("%1 points").arg(most)));
    }

    // A figure's curves are as thick, for its size, as the window's: at 3 pixels a layout
    // pixel a 1 px curve is about 3 pixels across, not a one-pixel hairline (the pen was
    // cosmetic, one device pixel, whatever the resolution). Measured on joint 1's error
    // once it has settled, a nearly flat blue line: across it, column by column.
    void curvesScaleWithTheFiguresResolution() {
        MainWindow w(false);
        QTemporaryDir dir;
        const ui::ChartExportOptions o = errorsAtThreePixels(dir);
        QString error;
        QVERIFY2(exportAfterSevenSeconds(w, o, &error), qPrintable(error));
        const QImage png(QDir(o.dir).filePath("errors.png"));
        QVERIFY(!png.isNull());
        const auto blue = [](QRgb c) { return qBlue(c) > qRed(c) + 60 && qBlue(c) > 120; };
        std::vector<int> widths;
        for (int x = png.width() / 2; x < png.width() * 8 / 10; x += 7) {
            int run = 0, best = 0;
            for (int y = 0; y < png.height(); ++y) {
                run = blue(png.pixel(x, y)) ? run + 1 : 0;
                best = std::max(best, run);
            }
            if (best > 0) widths.push_back(best);
        }
        QVERIFY2(widths.size() > 20, qPrintable(QString("%1 columns").arg(widths.size())));
        std::nth_element(widths.begin(), widths.begin() + long(widths.size() / 2), widths.end());
        const int median = widths[widths.size() / 2];
        QVERIFY2(median >= 2 && median <= 8, qPrintable(QString("%1 px across").arg(median)));
    }

    void oneChartInOneFormat() {
        MainWindow w(false);
        w.useScenario(quickScenario());
        runTo(w, 0.5);
        QTemporaryDir dir;
        ui::ChartExportOptions o;
        o.dir = dir.path();
        o.size = {QSize(1000, 800), 150.0};
        o.charts = {ChartPanel::Phase};
        o.wholeRun = true;
        o.pdf = true;
        QString error;
        const std::optional<QStringList> files = ui::exportCharts(w.charts(), w.runs(), o, &error);
        QVERIFY2(files, qPrintable(error));
        QCOMPARE(*files, (QStringList{dir.filePath("phase.png"), dir.filePath("phase.pdf"),
                                      dir.filePath("charts.json")}));
        QCOMPARE(readAll(dir.filePath("phase.pdf")).left(5), "%PDF-");
        QCOMPARE(QImage(files->front()).size(), QSize(1000, 800));
        const QJsonObject record = json(readAll(files->last()));
        QCOMPARE(record["timeRange"].toArray().at(1).toDouble(),
                 w.history().samples().back().t);  // the whole run
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 3);
    }

    void sizesThatCannotBeExportedAreRefused() {
        QCOMPARE(ui::figureSizeProblem({QSize(1800, 1200), 300}), QString());
        QVERIFY(ui::figureSizeProblem({QSize(99, 500), 96}).contains("[100, 20000] px"));
        QVERIFY(ui::figureSizeProblem({QSize(800, 600), 1300}).contains("[72, 1200] dpi"));
        QVERIFY(ui::figureSizeProblem({QSize(600, 400), 300}).contains("192 × 128"));
        MainWindow w(false);
        QTemporaryDir dir;
        ui::ChartExportOptions o;
        o.dir = dir.filePath("none");
        o.size = {QSize(600, 400), 300};
        QString error;
        QVERIFY(!ui::exportCharts(w.charts(), w.runs(), o, &error));
        QVERIFY(error.contains("too small"));
        o.size = {QSize(1800, 1200), 300};
        o.png = false;
        QVERIFY(!ui::exportCharts(w.charts(), w.runs(), o, &error));
        QVERIFY(error.contains("no format"));
        QVERIFY(!QDir(o.dir).exists());  // nothing written
    }

    // The dialog keeps the figure's pixels whatever unit shows them.
    void theDialogShowsPixelsOrMillimetres() {
        ui::ChartExportDialog d;
        ui::ChartExportOptions o;
        o.size = {QSize(1800, 1200), 300};
        d.setOptions(o);
        auto* unit = d.findChild<QComboBox*>("exportUnit");
        auto* width = d.findChild<QDoubleSpinBox*>("exportWidth");
        QVERIFY(unit && width);
        unit->setCurrentIndex(1);  // millimetres
        QCOMPARE(width->value(), 152.4);
        QCOMPARE(d.options().size.pixels, QSize(1800, 1200));
        // In mm the paper size holds when the resolution changes: more pixels.
        d.findChild<QDoubleSpinBox*>("exportDpi")->setValue(600);
        QCOMPARE(d.options().size.pixels, QSize(3600, 2400));
        unit->setCurrentIndex(0);
        QCOMPARE(width->value(), 3600.0);
    }

    // A CSV and its record take their names together.
    void aCsvHasItsRecordBeside() {
        MainWindow w(false);
        w.useScenario(quickScenario());
        runTo(w, 0.2);
        QTemporaryDir dir;
        const QString csv = dir.filePath("trajectory.csv");
        io::ExportRecord r = ui::recordRun(*w.runs().selected(), "trajectory");
        QString error;
        QVERIFY2(ui::writeRunCsv(w.history().samples(), csv, &error, io::exportRecordJson(r)),
                 qPrintable(error));
        const QJsonObject record = json(readAll(dir.filePath("trajectory.csv.json")));
        QCOMPARE(record["what"].toString(), "trajectory");
        QCOMPARE(record["runs"].toArray().first()["samples"].toInt(),
                 int(w.history().samples().size()));
        QCOMPARE(recordedScenario(record), io::scenarioToJson(w.runs().selected()->applied));
        const QString runs = dir.filePath("runs.csv");
        QVERIFY2(
            ui::writeRunsCsv(w.runs(), runs, &error,
                             io::exportRecordJson(ui::recordRuns(w.runs(), "runs", 0, 1, true))),
            qPrintable(error));
        QCOMPARE(json(readAll(dir.filePath("runs.csv.json")))["what"].toString(), "runs");
    }
};

QTEST_MAIN(TestChartExport)
#include "test_chart_export.moc"
