// References: analytic derivatives against central finite differences, shapes, names.
#include <QTest>

#include <cmath>
#include <numbers>
#include <vector>

#include "Tolerance.h"
#include "sim/Disturbance.h"
#include "sim/Reference.h"

namespace {

using sa::ReferenceKind;
using sa::ReferenceParams;

constexpr double kPi = std::numbers::pi;

ReferenceParams makeParams(ReferenceKind kind) {
    ReferenceParams p;
    p.kind = kind;
    // Not the defaults, so that a swapped amplitude or a missing ω factor shows.
    p.amplitude1 = 0.7;
    p.amplitude2 = 1.3;
    p.frequency = 1.7;
    p.riseTime = 0.4;
    p.step1 = 0.9;
    p.step2 = -0.6;
    return p;
}

// Sample times: a grid plus every edge's start and end, where a wrong smoothstep would show.
std::vector<double> sampleTimes(const ReferenceParams& p) {
    std::vector<double> ts;
    for (double t = 0.0013; t < 12.0; t += 0.0173) ts.push_back(t);
    const double period = 2.0 * kPi / p.frequency;
    for (int k = 0; k < 4; ++k) {
        for (double edge : {k * period, k * period + 0.5 * period}) {
            ts.push_back(edge + 1e-3);
            ts.push_back(edge + 0.5 * p.riseTime);
            ts.push_back(edge + p.riseTime + 1e-3);
            ts.push_back(edge + p.riseTime - 1e-3);
        }
    }
    return ts;
}

}  // namespace

class TestReference : public QObject {
    Q_OBJECT
  private slots:
    void derivativesMatchFiniteDifferences_data() {
        QTest::addColumn<int>("kind");
        for (ReferenceKind k : {ReferenceKind::PaperSine, ReferenceKind::Square,
                                ReferenceKind::Step, ReferenceKind::SumOfSines})
            QTest::newRow(std::string(sa::toString(k)).c_str()) << static_cast<int>(k);
    }
    void derivativesMatchFiniteDifferences() {
        QFETCH(int, kind);
        const ReferenceParams p = makeParams(static_cast<ReferenceKind>(kind));
        const sa::Vec2 start(0.2, 0.8);
        const double h = 1e-5;
        double worst = 0.0;
        for (double t : sampleTimes(p)) {
            const auto r = sa::evaluateReference(p, t, start);
            const auto rp = sa::evaluateReference(p, t + h, start);
            const auto rm = sa::evaluateReference(p, t - h, start);
            for (int j = 0; j < 2; ++j) {
                const double fdq = (rp.q[j] - rm.q[j]) / (2 * h);
                const double fddq = (rp.dq[j] - rm.dq[j]) / (2 * h);
                // Truncation h²/6 q''' is below 1e-6 for these amplitudes and rise times.
                SA_COMPARE_NEAR(r.dq[j], fdq, 1e-5);
                SA_COMPARE_NEAR(r.ddq[j], fddq, 1e-4);
                worst = std::max(worst, std::abs(r.dq[j]) + std::abs(r.ddq[j]));
            }
        }
        QVERIFY(worst > 0.1);  // the reference actually moves
    }

    void smoothstepIsC2() {
        const auto a = sa::smoothstep(0.0), b = sa::smoothstep(1.0), m = sa::smoothstep(0.5);
        QCOMPARE(a.s, 0.0);
        QCOMPARE(b.s, 1.0);
        QCOMPARE(a.ds, 0.0);
        QCOMPARE(b.ds, 0.0);
        QCOMPARE(a.dds, 0.0);
        QCOMPARE(b.dds, 0.0);
        SA_COMPARE_NEAR(m.s, 0.5, 1e-15);
        SA_COMPARE_NEAR(m.ds, 30.0 / 16.0, 1e-14);  // 30 u²(1−u)² at u = ½
        SA_COMPARE_NEAR(m.dds, 0.0, 1e-14);
        // Just inside the ends the second derivative is small: no jump in q̈d.
        QVERIFY(std::abs(sa::smoothstep(1e-6).dds) < 1e-4);
        QVERIFY(std::abs(sa::smoothstep(1.0 - 1e-6).dds) < 1e-4);
    }

    void paperSine() {
        ReferenceParams p;  // defaults: q1d = sin t, q2d = cos t
        const double t = 0.83;
        const auto r = sa::evaluateReference(p, t);
        SA_COMPARE_NEAR(r.q[0], std::sin(t), 1e-15);
        SA_COMPARE_NEAR(r.q[1], std::cos(t), 1e-15);
        SA_COMPARE_NEAR(r.dq[1], -std::sin(t), 1e-15);
        SA_COMPARE_NEAR(r.ddq[0], -std::sin(t), 1e-15);
    }

    void squareLevelsAndEdges() {
        const ReferenceParams p = makeParams(ReferenceKind::Square);
        const double period = 2.0 * kPi / p.frequency;
        for (int k = 0; k < 3; ++k) {
            const double t0 = k * period;
            // Rising edge starts at kT from −A and ends at kT + rise at +A.
            SA_COMPARE_NEAR(sa::evaluateReference(p, t0).q[0], -p.amplitude1, 1e-12);
            SA_COMPARE_NEAR(sa::evaluateReference(p, t0 + p.riseTime).q[1], p.amplitude2, 1e-12);
            SA_COMPARE_NEAR(sa::evaluateReference(p, t0 + 0.5 * p.riseTime).q[0], 0.0, 1e-12);
            // Flat top: no motion.
            const auto top = sa::evaluateReference(p, t0 + 0.3 * period);
            SA_COMPARE_NEAR(top.q[0], p.amplitude1, 1e-15);
            QCOMPARE(top.dq[0], 0.0);
            QCOMPARE(top.ddq[1], 0.0);
            // Falling edge at kT + T/2.
            SA_COMPARE_NEAR(sa::evaluateReference(p, t0 + 0.5 * period + p.riseTime).q[1],
                            -p.amplitude2, 1e-12);
            SA_COMPARE_NEAR(sa::evaluateReference(p, t0 + 0.8 * period).q[0], -p.amplitude1, 1e-15);
        }
    }

    void stepStartsAtInitialPose() {
        const ReferenceParams p = makeParams(ReferenceKind::Step);
        const sa::Vec2 start(0.2, 0.8);
        const auto r0 = sa::evaluateReference(p, 0.0, start);
        QCOMPARE(r0.q[0], 0.2);
        QCOMPARE(r0.q[1], 0.8);
        QCOMPARE(r0.dq[0], 0.0);
        const auto r1 = sa::evaluateReference(p, p.riseTime + 1.0, start);
        QCOMPARE(r1.q[0], p.step1);
        QCOMPARE(r1.q[1], p.step2);
        // Without a start pose the step starts from zero.
        QCOMPARE(sa::evaluateReference(p, 0.0).q[1], 0.0);
        SA_COMPARE_NEAR(sa::evaluateReference(p, 0.5 * p.riseTime).q[0], 0.5 * p.step1, 1e-15);
    }

    void sumOfSines() {
        const ReferenceParams p = makeParams(ReferenceKind::SumOfSines);
        const double t = 1.1, w = p.frequency;
        auto f = [&](double a, double th) {
            return a * (std::sin(th) + 0.5 * std::sin(2 * th) + 0.25 * std::sin(3 * th));
        };
        const auto r = sa::evaluateReference(p, t);
        SA_COMPARE_NEAR(r.q[0], f(p.amplitude1, w * t), 1e-14);
        SA_COMPARE_NEAR(r.q[1], f(p.amplitude2, w * t + kPi / 2), 1e-14);
    }

    void namesRoundTrip() {
        for (auto name : {"sine", "square", "step", "sines"}) {
            ReferenceKind k{};
            QVERIFY(sa::parseReference(name, k));
            QCOMPARE(QString::fromUtf8(sa::toString(k).data(), sa::toString(k).size()),
                     QString(name));
        }
        ReferenceKind k = ReferenceKind::Step;
        QVERIFY(!sa::parseReference("triangle", k));
        QVERIFY(k == ReferenceKind::Step);
        const auto* c = sa::findChoice<ReferenceParams>("kind");
        QVERIFY(c != nullptr);
        ReferenceParams p;
        QVERIFY(c->set(p, "square"));
        QVERIFY(p.kind == ReferenceKind::Square);
        QVERIFY(!c->set(p, "nope"));
        QCOMPARE(c->get(p), std::string_view("square"));
    }

    void validation() {
        sa::validate(ReferenceParams{}, "reference");
        ReferenceParams p = makeParams(ReferenceKind::Square);
        p.riseTime = kPi / p.frequency + 1e-3;  // longer than half a period
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "reference"), "reference.riseTime");
        p.riseTime = kPi / p.frequency;  // exactly half a period is allowed
        sa::validate(p, "reference");
        p.kind = ReferenceKind::PaperSine;  // the rule concerns the square only
        p.riseTime = 50.0;
        sa::validate(p, "reference");
        p.frequency = 0.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "reference"), "reference.frequency");
        p = ReferenceParams{};
        p.amplitude2 = -0.1;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "reference"), "reference.amplitude2");
        p = ReferenceParams{};
        p.riseTime = 0.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "reference"), "reference.riseTime");
    }

    void disturbanceIsThePapers() {
        sa::DisturbanceParams d;  // A = ω = 1: 0.2 sin t + 0.1 sin 2t
        for (double t : {0.0, 0.4, 2.5, 7.1}) {
            const sa::Vec2 g = sa::disturbance(d, t);
            SA_COMPARE_NEAR(g[0], 0.2 * std::sin(t) + 0.1 * std::sin(2 * t), 1e-15);
            QCOMPARE(g[0], g[1]);
        }
        d.amplitude = 2.0;
        d.frequency = 3.0;
        SA_COMPARE_NEAR(sa::disturbance(d, kPi / 6).x(), 2.0 * (0.2 * 1.0 + 0.1 * 0.0), 1e-15);
        d.amplitude = -1.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(d, "disturbance"), "disturbance.amplitude");
        d = {};
        d.frequency = -2.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(d, "disturbance"), "disturbance.frequency");
    }
};

QTEST_APPLESS_MAIN(TestReference)
#include "test_reference.moc"
