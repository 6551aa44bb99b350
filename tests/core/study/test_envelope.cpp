// The study's envelope: the default box around :paper-table1's setting worked out by hand,
// its text read back to the same box, the corners and centre, draws inside and outside
// it, and refusals.
#include <QTest>

#include <cmath>

#include "study/Envelope.h"

namespace {

sa::Scenario paperTable1() {
    sa::Scenario s;
    s.uncertainty.percent = 10;
    s.initial.q1 = 0.2;
    s.initial.q2 = 0.8;
    s.disturbance.amplitude = 1.0;
    return s;
}

double valueOf(const sa::SetPoint& p, const std::string& path) {
    for (const auto& [f, v] : p.changes)
        if (f.path == path) return v;
    return NAN;
}

}  // namespace

class TestEnvelope : public QObject {
    Q_OBJECT
  private slots:
    // The reference starts at q_d(0) = (sin 0, cos 0) = (0, 1): the initial error
    // (0.2, −0.2) of both signs puts q1(0) in [−0.2, 0.2] and q2(0) in [1.2, 0.8].
    void defaultBoxAroundThePapersSetting() {
        const sa::Envelope e = sa::defaultEnvelope(paperTable1());
        QCOMPARE(e.text(), std::string("uncertainty.percent=-10..10;initial.q1=-0.2..0.2&"
                                       "initial.q2=1.2..0.8;disturbance.amplitude=0..2"));
        QCOMPARE(e.factors.size(), std::size_t{3});
    }
    void armImperfectionsFormOneFactor() {
        sa::Scenario s = paperTable1();
        s.sensor.noise = 2e-4;
        s.event.payload = 0.3;
        const sa::Envelope e = sa::defaultEnvelope(s);
        QCOMPARE(e.factors.size(), std::size_t{4});
        QCOMPARE(e.factors[3].fields.size(), std::size_t{2});
        QCOMPARE(e.factors[3].fields[0].field.path, std::string("sensor.noise"));
        QCOMPARE(e.factors[3].fields[0].lo, 1e-4);
        QCOMPARE(e.factors[3].fields[1].hi, 0.3 * 1.5);
    }
    void noInitialFactorOnTheReference() {
        sa::Scenario s = paperTable1();
        s.initial.q1 = 0.0;
        s.initial.q2 = 1.0;
        QCOMPARE(sa::defaultEnvelope(s).factors.size(), std::size_t{2});
    }
    void textReadsBackToTheSameBox() {
        const sa::Envelope e = sa::defaultEnvelope(paperTable1());
        std::string error;
        const auto back = sa::parseEnvelope(e.text(), &error);
        QVERIFY2(back, error.c_str());
        QCOMPARE(back->text(), e.text());
        QCOMPARE(back->factors[1].fields[1].lo, 1.2);
    }
    // 2³ corners, the first factor slowest, then the centre.
    void cornersThenCentre() {
        const auto points = sa::envelopeCorners(sa::defaultEnvelope(paperTable1()));
        QCOMPARE(points.size(), std::size_t{9});
        QCOMPARE(valueOf(points[0], "uncertainty.percent"), -10.0);
        QCOMPARE(valueOf(points[0], "initial.q2"), 1.2);
        QCOMPARE(valueOf(points[0], "disturbance.amplitude"), 0.0);
        QCOMPARE(valueOf(points[1], "disturbance.amplitude"), 2.0);
        QCOMPARE(valueOf(points[1], "uncertainty.percent"), -10.0);
        QCOMPARE(valueOf(points[4], "uncertainty.percent"), 10.0);
        QCOMPARE(valueOf(points[4], "initial.q1"), -0.2);
        QCOMPARE(valueOf(points[7], "initial.q1"), 0.2);
        QCOMPARE(valueOf(points[8], "uncertainty.percent"), 0.0);
        QCOMPARE(valueOf(points[8], "initial.q1"), 0.0);
        QCOMPARE(valueOf(points[8], "initial.q2"), 1.0);
        QCOMPARE(valueOf(points[8], "disturbance.amplitude"), 1.0);
    }
    // Inside: every value between its ends, the joined fields at the same fraction.
    void drawsInsideStayInTheBox() {
        const auto points = sa::drawInside(sa::defaultEnvelope(paperTable1()), 200, 7);
        QCOMPARE(points.size(), std::size_t{200});
        double lo = 1, hi = 0;
        for (const auto& p : points) {
            const double u = valueOf(p, "uncertainty.percent");
            QVERIFY(u >= -10 && u <= 10);
            const double q1 = valueOf(p, "initial.q1"), q2 = valueOf(p, "initial.q2");
            const double f = (q1 + 0.2) / 0.4;
            QVERIFY(std::abs(q2 - (1.2 - 0.4 * f)) < 1e-12);
            const double a = valueOf(p, "disturbance.amplitude");
            QVERIFY(a >= 0 && a <= 2);
            lo = std::min(lo, f), hi = std::max(hi, f);
        }
        QVERIFY(lo < 0.05 && hi > 0.95);  // the draws fill the box
        // The same seed draws the same points; another seed others.
        const auto again = sa::drawInside(sa::defaultEnvelope(paperTable1()), 200, 7);
        const auto other = sa::drawInside(sa::defaultEnvelope(paperTable1()), 200, 8);
        QCOMPARE(again[17].label(), points[17].label());
        QVERIFY(other[17].label() != points[17].label());
    }
    // Outside: each factor beyond one of its ends by up to half the width, or at the end
    // of its field's range (disturbance.amplitude cannot go below 0).
    void drawsOutsideLeaveTheBox() {
        const auto points = sa::drawOutside(sa::defaultEnvelope(paperTable1()), 200, 7);
        int below = 0, above = 0;
        for (const auto& p : points) {
            const double u = valueOf(p, "uncertainty.percent");
            QVERIFY((u < -10 && u >= -20) || (u > 10 && u <= 20));
            const double q1 = valueOf(p, "initial.q1");
            QVERIFY((q1 < -0.2 && q1 >= -0.4) || (q1 > 0.2 && q1 <= 0.4));
            const double a = valueOf(p, "disturbance.amplitude");
            QVERIFY(a == 0.0 || (a > 2 && a <= 3));
            (u < 0 ? below : above) += 1;
        }
        QVERIFY(below > 60 && above > 60);
    }
    void refusals() {
        std::string error;
        QVERIFY(!sa::parseEnvelope("uncertainty.percent=-10", &error));
        QVERIFY(error.find("FIELD=LO..HI") != std::string::npos);
        QVERIFY(!sa::parseEnvelope("nosuch.field=0..1", &error));
        QVERIFY(error.find("unknown field nosuch.field") != std::string::npos);
        QVERIFY(!sa::parseEnvelope("plant.kind=0..1", &error));
        QVERIFY(!sa::parseEnvelope("uncertainty.percent=0..1;uncertainty.percent=2..3", &error));
        QVERIFY(error.find("named twice") != std::string::npos);
        QVERIFY(!sa::parseEnvelope("disturbance.amplitude=-1..1", &error));
        QVERIFY(error.find("disturbance.amplitude") != std::string::npos);
        QVERIFY(!sa::parseEnvelope("uncertainty.percent=0..1;;", &error));
    }
};

QTEST_MAIN(TestEnvelope)
#include "test_envelope.moc"
