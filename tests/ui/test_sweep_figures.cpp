// The figures of a sweep, through their data rather than pixels: a 2-D grid's heat map
// puts each run's worse joint in its cell, shows diverged and refused points as such,
// runs both axes upwards whatever the sweep's direction, and one colour scale covers
// every controller's map.
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "plot/HeatMapView.h"
#include "plot/SweepFigures.h"

using namespace sa;
using namespace sa::ui;

namespace {

// The two rows (joints 1 and 2) of one run at a grid point.
void addRun(SweepFigures& f, std::size_t point, ControllerKind k, const char* status, double rms1,
            double rms2, std::vector<double> values) {
    for (int j = 1; j <= 2; ++j) {
        io::SweepRow r;
        r.point = point;
        r.run = point;
        r.controller = k;
        r.joint = j;
        r.values = values;
        r.status = status;
        r.runStatus = std::string(status) == "refused"    ? std::optional<RunStatus>{}
                      : std::string(status) == "diverged" ? RunStatus::Diverged
                                                          : RunStatus::Finished;
        r.metrics.rmsError = j == 1 ? rms1 : rms2;
        f.add(r);
    }
}

}  // namespace

class TestSweepFigures : public QObject {
    Q_OBJECT
  private slots:
    void cellsHoldTheWorseJoint() {
        // Axis u = uncertainty.percent from 10 down to -10 (3 values, the slow axis),
        // axis d = disturbance.amplitude 1, 2 (fast).
        SweepFigures f({"uncertainty.percent", "disturbance.amplitude"}, {3, 2});
        const double u[] = {10, 0, -10}, d[] = {1, 2};
        for (std::size_t p = 0; p < 6; ++p) {
            const char* status = p == 4 ? "diverged" : p == 1 ? "refused" : "finished";
            addRun(f, p, ControllerKind::Smc, status, 0.01 * double(p + 1), 0.005,
                   {u[p / 2], d[p % 2]});
        }
        const HeatMapData m = f.heatMap(ControllerKind::Smc, 0);  // rmsError
        QCOMPARE(m.x, (std::vector<double>{-10, 0, 10}));         // reversed to increase
        QCOMPARE(m.y, (std::vector<double>{1, 2}));
        // The axes in the parameter tables' words, not the file keys.
        QCOMPARE(m.xLabel, QString("Δ parameter error [%]"));
        QCOMPARE(m.yLabel, QString("A scale"));
        // Point p sits at u[p / 2], d[p % 2]; x index of u = 10, 0, -10 is 2, 1, 0.
        for (std::size_t p = 0; p < 6; ++p) {
            const std::size_t cell = m.index(2 - p / 2, p % 2);
            if (p == 4) {
                QCOMPARE(m.kind[cell], CellKind::Diverged);
            } else if (p == 1) {
                QCOMPARE(m.kind[cell], CellKind::Refused);
            } else {
                QCOMPARE(m.kind[cell], CellKind::Value);
                QCOMPARE(m.value[cell], std::max(0.01 * double(p + 1), 0.005));
            }
        }
        QVERIFY(f.heatMap(ControllerKind::Ctc, 0).x.empty());  // no runs of ctc
    }
    void oneScaleForEveryMap() {
        HeatMapData a, b;
        a.value = {0.001, 0.5};
        a.kind = {CellKind::Value, CellKind::Diverged};
        b.value = {0.2, 1.0};
        b.kind = {CellKind::Value, CellKind::Value};
        const ColourScale s = ColourScale::over({&a, &b});
        QCOMPARE(s.lo, 0.001);  // the diverged 0.5 is no value of the scale
        QCOMPARE(s.hi, 1.0);
        QVERIFY(s.log);  // three decades
        QCOMPARE(s.position(0.001), 0.0);
        QCOMPARE(s.position(1.0), 1.0);
        QVERIFY(std::abs(s.position(std::sqrt(0.001)) - 0.5) < 1e-12);
        b.value = {0.2, 0.9};
        a.value = {0.1, 0.5};
        QVERIFY(!ColourScale::over({&a, &b}).log);
    }
    void hoverNamesTheCell() {
        SweepFigures f({"uncertainty.percent", "disturbance.amplitude"}, {2, 2});
        for (std::size_t p = 0; p < 4; ++p)
            addRun(f, p, ControllerKind::Nftsmc, p == 3 ? "diverged" : "finished", 0.02, 0.01,
                   {p < 2 ? -5.0 : 5.0, p % 2 ? 2.0 : 1.0});
        HeatMapView view;
        const HeatMapData m = f.heatMap(ControllerKind::Nftsmc, 0);
        view.setData(m, ColourScale::over({&m}));
        view.resize(400, 300);
        QCOMPARE(view.cellText(m.index(1, 1)),
                 QString("Δ parameter error [%] = 5\nA scale = 2\ndiverged"));
        QCOMPARE(view.cellText(m.index(0, 0)),
                 QString("Δ parameter error [%] = -5\nA scale = 1\nRMS error = 0.02 rad"));
        // The cell under the grid's lower-left and upper-right corners.
        QCOMPARE(view.cellAt(QPoint(70, 250)), std::optional<std::size_t>(m.index(0, 0)));
        QCOMPARE(view.cellAt(QPoint(280, 35)), std::optional<std::size_t>(m.index(1, 1)));
        QCOMPARE(view.cellAt(QPoint(5, 5)), std::optional<std::size_t>());
    }
    // A one-field sweep's curves: the x axis in the parameter table's words, not the key.
    void curvesNameTheFieldInWords() {
        SweepFigures f({"uncertainty.percent"}, {3});
        for (std::size_t p = 0; p < 3; ++p)
            addRun(f, p, ControllerKind::Smc, "finished", 0.01 * double(p + 1), 0.005,
                   {-10.0 + 10.0 * double(p)});
        QTemporaryDir dir;
        QString error;
        QVERIFY2(f.write(dir.path(), {}, {}, &error), qPrintable(error));
        QFile svg(QDir(dir.path()).filePath("curve-rmsError.svg"));
        QVERIFY2(svg.open(QIODevice::ReadOnly), qPrintable(svg.fileName()));
        const QString text = QString::fromUtf8(svg.readAll());
        QVERIFY(text.contains("parameter error [%]"));
        QVERIFY(!text.contains("uncertainty.percent"));
    }
};

QTEST_MAIN(TestSweepFigures)
#include "test_sweep_figures.moc"
