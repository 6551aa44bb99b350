// The hot path allocates nothing: a counting global operator new watches one
// evaluation of the fuzzy nominal model and of each type reducer.
#include <QTest>

#include <array>
#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "AllocationCounter.h"
#include "fuzzy/FuzzyNominalModel.h"

using sa::test::allocationCount;

class TestFuzzyNoAlloc : public QObject {
    Q_OBJECT
  private slots:
    void evaluationDoesNotAllocate() {
        for (int k = 0; k < 6; ++k) {
            for (int sets : {3, 7}) {
                sa::FuzzyModelParams p;
                p.setsPerJoint = sets;
                p.reducer = static_cast<sa::TypeReducerKind>(k);
                p.exactCoriolis = true;
                const sa::FuzzyNominalModel model(sa::ArmParams{}, p);
                const long before = allocationCount();
                double sink = 0.0;
                for (int i = 0; i < 100; ++i) {
                    const sa::Vec2 q(-1.5 + 0.03 * i, 1.2 - 0.025 * i), dq(0.3, -0.2);
                    sink += model.inertia(q).sum() + model.gravity(q).sum() +
                            model.coriolisTimesVelocity(q, dq).sum();
                }
                QCOMPARE(allocationCount() - before, 0L);
                QVERIFY(std::isfinite(sink));
            }
        }
    }
    void countingWorks() {
        // The counter must see the library's allocations, or the test above proves
        // nothing: building the model fills its vectors of rules and local models.
        const long before = allocationCount();
        const sa::FuzzyNominalModel model(sa::ArmParams{}, sa::FuzzyModelParams{});
        QVERIFY(allocationCount() > before);
        std::vector<sa::Firing> f;
        const long beforeFirings = allocationCount();
        model.firings(sa::Vec2(0.1, 0.2), f);  // the display path may allocate: it does once
        QVERIFY(allocationCount() > beforeFirings);
        QCOMPARE(int(f.size()), 9);
    }
};

QTEST_APPLESS_MAIN(TestFuzzyNoAlloc)
#include "test_fuzzy_no_alloc.moc"
