// The arm view's torque labels, at several poses and view sizes: each whole inside the
// view, clear of the other, and over none of the drawn arms (links, joint discs, the
// reference pose and the other runs' arms).
#include <QApplication>
#include <QTest>
#include <numbers>

#include "WindowTest.h"
#include "views/ArmView.h"

using namespace sa;

namespace {

Sample posed(const std::array<double, 2>& q) {
    Sample s;
    s.q = q;
    return s;
}

QString rect(const QRectF& r) {
    return QString("%1,%2 %3×%4").arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height());
}

}  // namespace

class TestArmView : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { sa::test::useTestPaths(); }

    void torqueLabelsClearOfTheArms() {
        constexpr double pi = std::numbers::pi;
        // (q1, q2): upright, folded, reaching into each corner and down.
        const std::vector<std::array<double, 2>> poses{
            {0.0, 0.0},         {pi / 4, pi / 2}, {-3 * pi / 4, 0.3}, {pi / 2, 0.0},
            {-pi / 2, -pi / 2}, {pi, 0.0},        {2.3, -2.0},        {0.8, 0.1},
            {-0.8, -0.1},       {2.4, 0.1},       {-2.4, 0.0}};
        ui::ArmView v;
        v.setArm(ArmParams{});
        for (const QSize size :
             {QSize(360, 360), QSize(260, 480), QSize(480, 260), QSize(220, 220)}) {
            v.resize(size);
            for (std::size_t i = 0; i < poses.size(); ++i) {
                Sample s;
                s.q = poses[i];
                s.qd = poses[(i + 3) % poses.size()];
                s.tau = {-19.12, 6.29};
                // Two other runs beside it, in other poses.
                v.setGhosts({{posed(poses[(i + 1) % poses.size()]), Qt::red},
                             {posed(poses[(i + 5) % poses.size()]), Qt::blue}});
                v.setSample(s);
                const QPainterPath arms = v.armShape();
                QVERIFY(!arms.isEmpty());
                const std::array<QRectF, 2> r = v.torqueLabelRects();
                const QString at = QString("%1×%2, pose (%3, %4): ")
                                       .arg(size.width())
                                       .arg(size.height())
                                       .arg(s.q[0])
                                       .arg(s.q[1]);
                for (int j = 0; j < 2; ++j) {
                    QVERIFY2(r[j].width() > 40 && r[j].height() > 8, qPrintable(at + rect(r[j])));
                    QVERIFY2(QRectF(v.rect()).contains(r[j]), qPrintable(at + rect(r[j])));
                    QVERIFY2(!arms.intersects(r[j]),
                             qPrintable(
                                 at + QString("Γ%1 at %2 over an arm").arg(j + 1).arg(rect(r[j]))));
                }
                QVERIFY2(!r[0].intersects(r[1]),
                         qPrintable(at + rect(r[0]) + " and " + rect(r[1])));
            }
        }
    }
};

QTEST_MAIN(TestArmView)
#include "test_arm_view.moc"
