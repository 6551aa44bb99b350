// The parameter table mechanism: ranges, messages, field lookup.
#include <QTest>

#include "Tolerance.h"
#include "control/SwitchingFunction.h"
#include "dynamics/ArmParams.h"
#include "dynamics/Plant.h"
#include "fuzzy/TypeReducer.h"
#include "params/EnumNames.h"
#include "params/Param.h"
#include "sim/Reference.h"

namespace {

enum class Colour { Red, Green, Blue };
constexpr auto kColourNames = sa::enumNames<Colour>({
    {Colour::Red, "red"},
    {Colour::Green, "green"},
});

// Each name parses back to its value, and no two entries share a name or a value.
template <class Table>
bool roundTrips(const Table& t) {
    for (std::size_t i = 0; i < t.values().size(); ++i) {
        auto v = t.values()[(i + 1) % t.values().size()];
        if (!t.parse(t.nameOf(t.values()[i]), v) || v != t.values()[i]) return false;
        for (std::size_t j = 0; j < i; ++j)
            if (t.names()[j] == t.names()[i] || t.values()[j] == t.values()[i]) return false;
    }
    return true;
}

}  // namespace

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
    void enumNames() {
        QCOMPARE(kColourNames.nameOf(Colour::Green), std::string_view("green"));
        QCOMPARE(kColourNames.nameOf(Colour::Blue), std::string_view("?"));
        Colour c = Colour::Blue;
        QVERIFY(kColourNames.parse("red", c));
        QCOMPARE(c, Colour::Red);
        QVERIFY(!kColourNames.parse("blue", c));
        QVERIFY(!kColourNames.parse("Red", c));
        QCOMPARE(c, Colour::Red);  // left alone
        QCOMPARE(sa::joinOptions(kColourNames.names()), std::string("red, green"));
        QCOMPARE(kColourNames.values().size(), std::size_t(2));
        static_assert(kColourNames.nameOf(Colour::Red) == "red");
        QVERIFY(roundTrips(kColourNames));
        QVERIFY(roundTrips(sa::kSwitchingNames));
        QVERIFY(roundTrips(sa::kPlantKindNames));
        QVERIFY(roundTrips(sa::kTypeReducerNames));
        QVERIFY(roundTrips(sa::kReferenceNames));
    }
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
