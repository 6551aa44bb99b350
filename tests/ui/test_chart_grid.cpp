// The charts' grid: which charts show and where, against cells worked out by hand.
#include <QTest>

#include "plot/ChartGrid.h"

using sa::ui::ChartPlace;
using sa::ui::placeCharts;
using sa::ui::rowsThatFit;

namespace {
// The window's charts in their layout order (ChartPanel::Chart's).
enum { P, E, T, S, Ph, St };
const std::vector<int> kLayout{P, St, E, T, S, Ph};
}  // namespace

class TestChartGrid : public QObject {
    Q_OBJECT
  private slots:
    void allFiveWithRoom() {
        const std::vector<int> wanted{P, E, S, T, Ph};
        const std::vector<ChartPlace> want{
            {P, 0, 0, 2}, {E, 1, 0, 1}, {T, 1, 1, 1}, {S, 2, 0, 1}, {Ph, 2, 1, 1}};
        QCOMPARE(placeCharts(kLayout, wanted, 0), want);
        QCOMPARE(placeCharts(kLayout, wanted, 3), want);
        QCOMPARE(placeCharts(kLayout, wanted, 9), want);
    }

    void twoRowsHoldTheFourChosenFirst() {
        // The phase plane was chosen longest ago: it goes; the four left pair up in
        // their layout order, the positions beside the errors.
        const std::vector<int> wanted{P, E, S, T, Ph};
        const std::vector<ChartPlace> want{{P, 0, 0, 1}, {E, 0, 1, 1}, {T, 1, 0, 1}, {S, 1, 1, 1}};
        QCOMPARE(placeCharts(kLayout, wanted, 2), want);
        // The phase plane chosen last: the torques, now the least recent, give way.
        const std::vector<int> swapped{Ph, P, E, S, T};
        const std::vector<ChartPlace> want2{
            {P, 0, 0, 1}, {E, 0, 1, 1}, {S, 1, 0, 1}, {Ph, 1, 1, 1}};
        QCOMPARE(placeCharts(kLayout, swapped, 2), want2);
    }

    void oneRowHoldsTwo() {
        const std::vector<int> wanted{E, P, T};
        const std::vector<ChartPlace> want{{P, 0, 0, 1}, {E, 0, 1, 1}};
        QCOMPARE(placeCharts(kLayout, wanted, 1), want);
    }

    void anOddNumberLeadsWithAWideChart() {
        const std::vector<int> three{S, E, Ph};
        const std::vector<ChartPlace> want{{E, 0, 0, 2}, {S, 1, 0, 1}, {Ph, 1, 1, 1}};
        QCOMPARE(placeCharts(kLayout, three, 0), want);
        const std::vector<int> one{T};
        QCOMPARE(placeCharts(kLayout, one, 0), (std::vector<ChartPlace>{{T, 0, 0, 2}}));
        QVERIFY(placeCharts(kLayout, {}, 2).empty());
    }

    void theStateSitsBesideThePositions() {
        const std::vector<int> six{P, E, S, T, Ph, St};
        const std::vector<ChartPlace> want{{P, 0, 0, 1}, {St, 0, 1, 1}, {E, 1, 0, 1},
                                           {T, 1, 1, 1}, {S, 2, 0, 1},  {Ph, 2, 1, 1}};
        QCOMPARE(placeCharts(kLayout, six, 0), want);
    }

    void rowsThatFitCases() {
        QCOMPARE(rowsThatFit(599, 268, 2), 2);  // 268 + 2 + 268 = 538
        QCOMPARE(rowsThatFit(538, 268, 2), 2);
        QCOMPARE(rowsThatFit(537, 268, 2), 1);
        QCOMPARE(rowsThatFit(808, 268, 2), 3);
        QCOMPARE(rowsThatFit(100, 268, 2), 1);  // never none
        QCOMPARE(rowsThatFit(500, 0, 2), 1);
    }
};

QTEST_APPLESS_MAIN(TestChartGrid)
#include "test_chart_grid.moc"
