// The slider's value ↔ position mapping and the spin box's decimals, for every field of
// every table: positions round-trip, values grow with the position and stay admissible
// (also as the spin box rounds them), and a default inside its range sits inside the
// slider, well away from the ends for the fields that span decades.
#include <QTest>
#include <cmath>
#include <string>
#include <type_traits>

#include "settings/NumberFormat.h"
#include "settings/SliderScale.h"
#include "sim/Scenario.h"

using namespace sa;
using sa::ui::SliderScale;

namespace {

constexpr int kSteps = 1000;

struct Row {
    std::string key;
    ParamInfo info;
    double def;
};

std::vector<Row> numbers() {
    std::vector<Row> out;
    const Scenario defaults;
    visitSections([&](auto section) {
        using T = std::remove_cvref_t<decltype(section.in(defaults))>;
        for (const Field<T>& f : T::fields())
            if (!f.isFlag())
                out.push_back(
                    {qualified(section.name, f.info.name), f.info, f.get(section.in(defaults))});
    });
    return out;
}

double rounded(double v, int decimals) {
    const double k = std::pow(10.0, decimals);
    return std::round(v * k) / k;
}

}  // namespace

class TestSliderScale : public QObject {
    Q_OBJECT
  private slots:
    void positionsRoundTrip() {
        for (const Row& r : numbers()) {
            const SliderScale s =
                SliderScale::forField(r.info, r.def, kSteps, ui::decimalsFor(r.info, r.def));
            for (int pos = 0; pos <= s.steps(); ++pos)
                QVERIFY2(s.positionOf(s.valueAt(pos)) == pos,
                         qPrintable(QString::fromStdString(r.key) + " at " + QString::number(pos)));
        }
    }
    void valuesGrowAndStayAdmissible() {
        for (const Row& r : numbers()) {
            const int decimals = ui::decimalsFor(r.info, r.def);
            const SliderScale s = SliderScale::forField(r.info, r.def, kSteps, decimals);
            const QString key = QString::fromStdString(r.key);
            for (int pos = 0; pos <= s.steps(); ++pos) {
                const double v = s.valueAt(pos);
                if (pos > 0) QVERIFY2(v > s.valueAt(pos - 1), qPrintable(key));
                // The slider spans the range where it is finite (up to an open end).
                if (std::isfinite(r.info.range.min) && std::isfinite(r.info.range.max))
                    QVERIFY2(r.info.range.contains(v), qPrintable(key));
                // What the spin box makes of it is admissible too.
                if (std::isfinite(r.info.range.min) && std::isfinite(r.info.range.max))
                    QVERIFY2(r.info.range.contains(rounded(v, decimals)),
                             qPrintable(key + " = " + QString::number(v)));
            }
            // Positions of values beyond the span go to its ends.
            QCOMPARE(s.positionOf(s.low() - 1.0), 0);
            QCOMPARE(s.positionOf(s.high() + 1.0), s.steps());
            QCOMPARE(s.positionOf(std::nan("")), 0);
        }
    }
    void theDefaultSitsInside() {
        for (const Row& r : numbers()) {
            const SliderScale s =
                SliderScale::forField(r.info, r.def, kSteps, ui::decimalsFor(r.info, r.def));
            const int pos = s.positionOf(r.def);
            const bool inside = r.def > r.info.range.min && r.def < r.info.range.max;
            if (inside)
                QVERIFY2(pos > 0 && pos < s.steps(),
                         qPrintable(QString::fromStdString(r.key) + " at " + QString::number(pos)));
            // Near its own value: the handle of the default shows the default.
            const double back = s.valueAt(pos);
            QVERIFY2(std::abs(back - r.def) <= 0.05 * std::max(std::abs(r.def), 1e-9) ||
                         std::abs(back - r.def) <= (s.high() - s.low()) / s.steps(),
                     qPrintable(QString::fromStdString(r.key)));
        }
    }
    void decadesGoLogarithmic() {
        for (const Row& r : numbers()) {
            if (r.key != "disturbance.amplitude" && r.key != "loop.duration" &&
                r.key != "controller.boundaryLayer")
                continue;
            const SliderScale s =
                SliderScale::forField(r.info, r.def, kSteps, ui::decimalsFor(r.info, r.def));
            QVERIFY2(s.logarithmic(), r.key.c_str());
            const double u = double(s.positionOf(r.def)) / s.steps();
            QVERIFY2(u > 0.2 && u < 0.8,
                     qPrintable(QString::fromStdString(r.key) + " at " + QString::number(u)));
        }
        // A range of the default's own size stays linear: β in (1, 2) around 1.5.
        ParamInfo beta{.name = "beta",
                       .range = {.min = 1.0, .max = 2.0, .minOpen = true, .maxOpen = true}};
        const SliderScale lin = SliderScale::forField(beta, 1.5, kSteps);
        QVERIFY(!lin.logarithmic());
        QCOMPARE(lin.positionOf(1.5), kSteps / 2);
        // An open lower end of a log scale is not reached; a closed one is, exactly.
        ParamInfo gain{.name = "k", .range = {.min = 0.0, .max = 1000.0, .minOpen = true}};
        QVERIFY(SliderScale::forField(gain, 5.0, kSteps).valueAt(0) > 0.0);
        ParamInfo amp{.name = "A", .range = {.min = 0.0, .max = 1000.0}};
        QCOMPARE(SliderScale::forField(amp, 1.0, kSteps).valueAt(0), 0.0);
        QCOMPARE(SliderScale::forField(amp, 1.0, kSteps).valueAt(kSteps), 1000.0);
    }
    void decimalsFitTheDefault() {
        ParamInfo phi{.name = "phi", .range = {.min = 0.0, .max = 2.0, .minOpen = true}};
        QCOMPARE(ui::decimalsFor(phi, 0.01), 4);  // 0.0100
        QCOMPARE(ui::decimalsFor(phi, 20.0), 1);  // 20.0
        QCOMPARE(ui::decimalsFor(phi, 1000.0), 0);
        QCOMPARE(ui::stepFor(phi, 0.01), 0.001);
        ParamInfo limit{.name = "torqueLimit", .range = {.min = 0.0, .max = 1.0e6}};
        QCOMPARE(ui::decimalsFor(limit, 0.0), 0);  // a default of 0 goes by the range
        ParamInfo whole{.name = "n", .range = {.min = 1.0, .max = 100.0}, .integer = true};
        QCOMPARE(ui::decimalsFor(whole, 1.0), 0);
        QCOMPARE(ui::stepFor(whole, 1.0), 1.0);
    }
};

QTEST_MAIN(TestSliderScale)
#include "test_slider_scale.moc"
