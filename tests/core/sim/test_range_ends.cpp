// Every numeric field of every scenario table at the finite ends of its range: the
// end itself, one ulp inside and one ulp outside (std::nextafter) are accepted or
// refused as the range says, and a refusal prints the value so that it reads back
// (strtod) to exactly the value refused, and the range so that its ends read back
// to exactly the table's: a message never contradicts itself.
#include <QTest>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sim/Scenario.h"

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The refusal of v by the table row, or nullopt when it is accepted.
std::optional<std::string> refusal(std::string_view section, const sa::ParamInfo& info, double v) {
    try {
        sa::checkRange(section, info, v);
    } catch (const sa::ValidationError& e) {
        return std::string(e.what());
    }
    return std::nullopt;
}

bool sameBits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// The number text at the start of s, and whether strtod read all of it.
double readNumber(const std::string& s, std::size_t& used) {
    const char* begin = s.c_str();
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    used = static_cast<std::size_t>(end - begin);
    return v;
}

// Checks the refusal message of v: "section.name = <v>: <rule>", <v> reading back to v;
// after "must lie in ", the range with both finite ends reading back to the table's.
void checkMessage(const std::string& full, const sa::Range& r, double v, const std::string& msg,
                  std::string_view rule) {
    const std::string head = full + " = ";
    QVERIFY2(msg.starts_with(head), msg.c_str());
    std::size_t used = 0;
    const double printed = readNumber(msg.substr(head.size()), used);
    QVERIFY2(used > 0 && msg.compare(head.size() + used, 2, ": ") == 0, msg.c_str());
    QVERIFY2(sameBits(printed, v), msg.c_str());
    const std::string why = msg.substr(head.size() + used + 2);
    QVERIFY2(why.starts_with(rule), msg.c_str());
    if (rule != "must lie in ") return;
    const std::string range = why.substr(rule.size());
    QVERIFY2(range == r.describe(), msg.c_str());
    const std::size_t comma = range.find(", ");
    QVERIFY2(comma != std::string::npos, msg.c_str());
    if (std::isfinite(r.min)) {
        QVERIFY2(sameBits(readNumber(range.substr(1), used), r.min), msg.c_str());
        QCOMPARE(used + 1, comma);
    }
    if (std::isfinite(r.max)) {
        QVERIFY2(sameBits(readNumber(range.substr(comma + 2), used), r.max), msg.c_str());
        QCOMPARE(comma + 2 + used + 1, range.size());
    }
}

struct Probe {
    std::string full;  // "section.name"
    std::string_view section;
    sa::ParamInfo info;
    double end;     // the range end probed
    double inward;  // +inf at the lower end, -inf at the upper one
    bool open;
};

std::vector<Probe> allEnds() {
    std::vector<Probe> probes;
    sa::Scenario s;
    sa::forEachSection(s, [&](std::string_view section, auto& sec) {
        using T = std::remove_cvref_t<decltype(sec)>;
        for (const auto& f : T::fields()) {
            const sa::Range& r = f.info.range;
            const std::string full = sa::qualified(section, f.info.name);
            if (std::isfinite(r.min))
                probes.push_back({full, section, f.info, r.min, kInf, r.minOpen});
            if (std::isfinite(r.max))
                probes.push_back({full, section, f.info, r.max, -kInf, r.maxOpen});
        }
    });
    return probes;
}

}  // namespace

class TestRangeEnds : public QObject {
    Q_OBJECT
  private slots:
    void everyFieldIsProbed() {
        std::size_t fields = 0;
        const sa::Scenario s;
        sa::forEachSection(s, [&](std::string_view section, const auto& sec) {
            using T = std::remove_cvref_t<decltype(sec)>;
            for (const auto& f : T::fields()) {
                ++fields;
                QVERIFY2(std::isfinite(f.info.range.min) || std::isfinite(f.info.range.max),
                         (sa::qualified(section, f.info.name) + ": no finite end").c_str());
            }
        });
        QVERIFY(fields > 30);
        QVERIFY(allEnds().size() >= fields);
    }

    void atTheEnd() {
        for (const Probe& p : allEnds()) {
            const auto why = refusal(p.section, p.info, p.end);
            if (!p.open) {
                // A closed end of a whole-number field must itself be whole, or it is not
                // admissible.
                QVERIFY2(!why, (p.full + ": closed end refused: " + why.value_or("")).c_str());
            } else {
                QVERIFY2(why, (p.full + ": open end accepted").c_str());
                checkMessage(p.full, p.info.range, p.end, *why, "must lie in ");
            }
        }
    }

    void oneUlpOutside() {
        for (const Probe& p : allEnds()) {
            const double v = std::nextafter(p.end, -p.inward);
            const auto why = refusal(p.section, p.info, v);
            QVERIFY2(why, (p.full + ": one ulp outside accepted").c_str());
            checkMessage(p.full, p.info.range, v, *why, "must lie in ");
        }
    }

    void oneUlpInside() {
        for (const Probe& p : allEnds()) {
            const double v = std::nextafter(p.end, p.inward);
            const auto why = refusal(p.section, p.info, v);
            if (!p.info.integer) {
                QVERIFY2(!why, (p.full + ": one ulp inside refused: " + why.value_or("")).c_str());
            } else {
                QVERIFY2(why, (p.full + ": a fraction accepted by a whole-number field").c_str());
                checkMessage(p.full, p.info.range, v, *why, "must be a whole number");
            }
        }
    }
};

QTEST_APPLESS_MAIN(TestRangeEnds)
#include "test_range_ends.moc"
