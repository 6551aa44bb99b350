// The parameter table mechanism: ranges, messages, field lookup.
#include <QTest>

#include <bit>
#include <cfloat>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <random>

#include "Tolerance.h"
#include "control/SwitchingFunction.h"
#include "dynamics/ArmParams.h"
#include "dynamics/Plant.h"
#include "fuzzy/TypeReducer.h"
#include "params/EnumNames.h"
#include "params/Number.h"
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

bool readsBack(const std::string& text, double v) {
    char* end = nullptr;
    const double back = std::strtod(text.c_str(), &end);
    return *end == '\0' && std::bit_cast<std::uint64_t>(back) == std::bit_cast<std::uint64_t>(v);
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
    void numbersReadBack() {
        std::vector<double> values{
            0.0,     -0.0,     0.1,     1.0 / 3.0, 100000.0,          1e-4, 1e16, 5e-324,
            DBL_MAX, -DBL_MIN, 86400.0, 1e9,       2.0000000000000004};
        for (const double v : {1e-4, 1e16, 100000.0, 3.141592653589793})
            for (const double dir : {0.0, 1e300}) values.push_back(std::nextafter(v, dir));
        std::mt19937_64 bits(20240601);
        while (values.size() < 2000) {
            const double v = std::bit_cast<double>(bits());
            if (std::isfinite(v)) values.push_back(v);
        }
        for (const double v : values) {
            const std::string readable = sa::number(v);
            const std::string shortest = sa::number(v, sa::NumberForm::Shortest);
            QVERIFY2(readsBack(readable, v), readable.c_str());
            QVERIFY2(readsBack(shortest, v), shortest.c_str());
            // Positional between 1e-4 and 1e16, so whole numbers read as such.
            const double a = std::abs(v);
            const bool positional = a == 0.0 || (a >= 1e-4 && a < 1e16);
            QCOMPARE(readable.find('e') == std::string::npos, positional);
            // Shortest is std::to_chars' own form, the one the output files hold.
            char buf[32];
            const auto r = std::to_chars(buf, buf + sizeof buf, v);
            QCOMPARE(shortest, std::string(buf, r.ptr));
        }
        QCOMPARE(sa::number(100000.0), std::string("100000"));
        QCOMPARE(sa::number(100000.0, sa::NumberForm::Shortest), std::string("1e+05"));
        QCOMPARE(sa::number(2.0000000000000004), std::string("2.0000000000000004"));
        QCOMPARE(sa::number(std::numeric_limits<double>::infinity()), std::string("inf"));
        QCOMPARE(sa::number(-std::numeric_limits<double>::infinity()), std::string("-inf"));
        QCOMPARE(sa::number(-std::nan("")), std::string("nan"));
    }
    void selfConsistentMessages() {
        // The printed value lies on the side of the bound the message says.
        const sa::ParamInfo rate{.name = "rate", .range = {.min = 1.0, .max = 100000.0}};
        const sa::ParamInfo whole{
            .name = "n", .range = {.min = 1.0, .max = 100.0}, .integer = true};
        const auto message = [](const sa::ParamInfo& info, double v) {
            try {
                sa::checkRange("loop", info, v);
            } catch (const sa::ValidationError& e) {
                return QString(e.what());
            }
            return QString();
        };
        QCOMPARE(message(rate, std::nextafter(100000.0, 1e300)),
                 QString("loop.rate = 100000.00000000001: must lie in [1, 100000]"));
        QCOMPARE(message(whole, std::nextafter(2.0, 3.0)),
                 QString("loop.n = 2.0000000000000004: must be a whole number"));
        QCOMPARE(QString::fromStdString(
                     sa::Range{.min = -3.141592653589793, .max = 3.141592653589793}.describe()),
                 QString("[-3.141592653589793, 3.141592653589793]"));
    }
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
