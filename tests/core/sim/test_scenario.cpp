// Scenario tables: defaults valid, errors name their fields.
#include <QTest>
#include <string>
#include <type_traits>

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

    // The window labels each field and option in words: every row of every table has them.
    void everyFieldAndOptionHasWords() {
        sa::visitSections([](auto section) {
            using T = std::remove_cvref_t<decltype(section.in(std::declval<sa::Scenario&>()))>;
            for (const sa::Field<T>& f : T::fields())
                QVERIFY2(!f.info.label.empty(), sa::qualified(section.name, f.info.name).c_str());
            for (const sa::ChoiceField<T>& c : T::choices()) {
                const std::string key = sa::qualified(section.name, c.name);
                QVERIFY2(!c.label.empty(), key.c_str());
                QVERIFY2(c.optionTitles.size() == c.options.size(), key.c_str());
                for (std::size_t i = 0; i < c.options.size(); ++i)
                    QVERIFY2(!c.optionTitle(i).empty(),
                             (key + " " + std::string(c.options[i])).c_str());
            }
        });
    }

    // The fields a reference kind reads, as its doc comments say (Reference.h).
    void eachReferenceUsesItsOwnFields() {
        using K = sa::ReferenceKind;
        const auto uses = [](K kind, const char* field) {
            sa::ReferenceParams p;
            p.kind = kind;
            return p.uses(field);
        };
        for (K k : {K::PaperSine, K::Square, K::SumOfSines}) {
            QVERIFY(uses(k, "amplitude1") && uses(k, "amplitude2") && uses(k, "frequency"));
            QVERIFY(!uses(k, "step1") && !uses(k, "step2"));
        }
        QVERIFY(!uses(K::PaperSine, "riseTime") && !uses(K::SumOfSines, "riseTime"));
        QVERIFY(uses(K::Square, "riseTime"));
        QVERIFY(uses(K::Step, "riseTime") && uses(K::Step, "step1") && uses(K::Step, "step2"));
        QVERIFY(!uses(K::Step, "amplitude1") && !uses(K::Step, "frequency"));
        // Every field of the table is used by some kind, and the kind itself always.
        for (const auto& f : sa::ReferenceParams::fields()) {
            bool some = false;
            for (K k : sa::kReferenceNames.values()) some = some || uses(k, f.info.name.data());
            QVERIFY2(some, f.info.name.data());
        }
        for (K k : sa::kReferenceNames.values()) QVERIFY(uses(k, "kind"));
    }
};

QTEST_APPLESS_MAIN(TestScenario)
#include "test_scenario.moc"
