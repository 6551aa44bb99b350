// Scenario tables: defaults valid, errors name their fields.
#include <QTest>

#include "Tolerance.h"
#include "sim/Scenario.h"

class TestScenario : public QObject {
    Q_OBJECT
  private slots:
    void defaultsAreValid() {
        sa::validate(sa::Scenario{});
        sa::validate(sa::LoopParams{}, "loop");
        sa::validate(sa::InitialState{}, "initial");
    }

    void loopRanges() {
        sa::LoopParams p;
        p.rate = 0.5;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "loop"), "loop.rate");
        p.rate = 200000.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "loop"), "loop.rate");
        p = {};
        p.duration = 0.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "loop"), "loop.duration");
        p.duration = 86401.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "loop"), "loop.duration");
        p = {};
        p.torqueLimit = -1.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "loop"), "loop.torqueLimit");
        p = {};
        p.divergeLimit = 0.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "loop"), "loop.divergeLimit");
        p = {};
        p.settleTolerance = 0.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "loop"), "loop.settleTolerance");
        p = {};
        p.torqueLimit = 0.0;  // unlimited
        sa::validate(p, "loop");
    }

    void loopStepCap() {
        sa::LoopParams p;
        p.rate = 100000.0;
        p.duration = 1000.0;  // exactly kMaxSteps
        sa::validate(p, "loop");
        p.duration = 1000.5;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "loop"), "loop.duration");
        try {
            sa::validate(p, "loop");
        } catch (const sa::ValidationError& e) {
            QCOMPARE(QString(e.what()),
                     QString("loop.duration = 1000.5 s: at 100000 Hz gives 100050000 steps; "
                             "must give from 1 to 100000000"));
        }
        p = {};
        p.rate = 1.0;
        p.duration = 0.5;  // less than one step
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "loop"), "loop.duration");
    }

    void initialState() {
        sa::InitialState x;
        x.q2 = 4.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(x, "initial"), "initial.q2");
        x = {};
        x.dq1 = std::nan("");
        SA_EXPECT_FIELD_ERROR(sa::validate(x, "initial"), "initial.dq1");
        for (const auto& f : sa::InitialState::fields()) QVERIFY(f.info.needsReset);
        QVERIFY(sa::findField<sa::LoopParams>("rate")->info.needsReset);
        QVERIFY(!sa::findField<sa::LoopParams>("torqueLimit")->info.needsReset);
    }

    void scenarioNamesTheSection() {
        sa::Scenario s;
        s.loop.rate = 0.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(s), "loop.rate");
        s = {};
        s.initial.q1 = -10.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(s), "initial.q1");
        s = {};
        s.reference.kind = sa::ReferenceKind::Square;
        s.reference.riseTime = 4.0;  // > π at ω = 1
        SA_EXPECT_FIELD_ERROR(sa::validate(s), "reference.riseTime");
        s = {};
        s.arm.m2 = 0.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(s), "arm.m2");
        s = {};
        s.disturbance.amplitude = -3.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(s), "disturbance.amplitude");
        s = {};
        s.control.nftsmc.beta = 2.3;  // the paper's 1 < β < 2
        SA_EXPECT_FIELD_ERROR(sa::validate(s), "nftsmc.beta");
    }
};

QTEST_APPLESS_MAIN(TestScenario)
#include "test_scenario.moc"
