// The loop allocates nothing per step: global operator new is counted while stepping.
#include <QTest>

#include <atomic>
#include <cstdlib>
#include <new>

#include "AllocationCounter.h"
#include "sim/Simulation.h"

using sa::test::allocationCount;

class TestNoAllocation : public QObject {
    Q_OBJECT
  private slots:
    void stepsDoNotAllocate_data() {
        QTest::addColumn<int>("controller");
        QTest::addColumn<int>("plant");
        for (sa::ControllerKind k : sa::allControllers())
            for (sa::PlantKind p : {sa::PlantKind::Bullet, sa::PlantKind::Analytic})
                QTest::newRow(
                    (std::string(sa::toString(k)) + "/" + std::string(sa::toString(p))).c_str())
                    << static_cast<int>(k) << static_cast<int>(p);
    }
    void stepsDoNotAllocate() {
        QFETCH(int, controller);
        QFETCH(int, plant);
        sa::Scenario s;
        s.control.controller.kind = static_cast<sa::ControllerKind>(controller);
        s.plant.kind = static_cast<sa::PlantKind>(plant);
        s.loop.duration = 1.0;
        const long atStart = allocationCount();
        sa::Simulation sim(s);                 // reset() reserves the recorder for the whole run
        QVERIFY(allocationCount() > atStart);  // the counting operator new is in use
        const long before = allocationCount();
        sim.runToEnd();
        const long during = allocationCount() - before;
        QCOMPARE(sim.stepCount(), 1000L);
        QCOMPARE(during, 0L);
    }
};

QTEST_APPLESS_MAIN(TestNoAllocation)
#include "test_no_allocation.moc"
