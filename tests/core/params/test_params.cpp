// The parameter table mechanism: ranges, messages, field lookup.
#include <QTest>

#include "Tolerance.h"
#include "dynamics/ArmParams.h"
#include "params/Param.h"

class TestParams : public QObject {
    Q_OBJECT
  private slots:
    void rangeNotation() {
        QCOMPARE(QString::fromStdString(
                     sa::Range{.min = 1, .max = 2, .minOpen = true, .maxOpen = true}.describe()),
                 QString("(1, 2)"));
        QCOMPARE(QString::fromStdString(sa::Range{.min = 0, .max = 10, .maxOpen = true}.describe()),
                 QString("[0, 10)"));
    }
    void rangeMembership() {
        const sa::Range open{.min = 1, .max = 2, .minOpen = true, .maxOpen = true};
        QVERIFY(!open.contains(1.0));
        QVERIFY(open.contains(1.5));
        QVERIFY(!open.contains(2.0));
        QVERIFY(!open.contains(std::nan("")));
        const sa::Range closed{.min = 1, .max = 2};
        QVERIFY(closed.contains(1.0));
        QVERIFY(closed.contains(2.0));
    }
    void messageNamesFieldValueAndRule() {
        sa::ArmParams p;
        p.m1 = -1.0;
        try {
            sa::validate(p, "arm");
            QFAIL("negative mass accepted");
        } catch (const sa::ValidationError& e) {
            QCOMPARE(QString::fromStdString(e.field()), QString("arm.m1"));
            QCOMPARE(QString(e.what()), QString("arm.m1 = -1: must lie in (0, 100]"));
        }
    }
    void nonFiniteRefused() {
        sa::ArmParams p;
        p.g = std::numeric_limits<double>::infinity();
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "arm"), "arm.g");
    }
    void defaultsAreValid() { sa::validate(sa::ArmParams{}, "arm"); }
    void lookupByName() {
        const auto* f = sa::findField<sa::ArmParams>("l2");
        QVERIFY(f != nullptr);
        sa::ArmParams p;
        f->set(p, 0.7);
        QCOMPARE(p.l2, 0.7);
        QCOMPARE(f->get(p), 0.7);
        QVERIFY(sa::findField<sa::ArmParams>("nope") == nullptr);
    }
};

QTEST_APPLESS_MAIN(TestParams)
#include "test_params.moc"
