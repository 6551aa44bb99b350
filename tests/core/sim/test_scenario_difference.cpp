// A run's name: its controller, then what differs from the base scenario.
#include <QTest>

#include <set>
#include <type_traits>

#include "control/ControllerRegistry.h"
#include "sim/ScenarioDifference.h"

class TestScenarioDifference : public QObject {
    Q_OBJECT
  private slots:
    void theSameScenarioIsItsController() {
        const sa::Scenario base;
        QCOMPARE(sa::describeDifference(base, base), std::string("nftsmc-t2"));
        sa::Scenario smc = base;
        smc.control.controller.kind = sa::ControllerKind::Smc;
        QCOMPARE(sa::describeDifference(base, smc), std::string("smc"));
    }

    void forPeopleBySymbolAndUnitRounded() {
        const sa::Scenario base;
        sa::Scenario run = base;
        run.uncertainty.percent = -30.0;
        run.control.controller.boundaryLayer = 0.005471624869265729;
        run.initial.q1 = 1.2;
        QCOMPARE(sa::describeDifference(base, run, sa::Wording::Symbols),
                 std::string("nftsmc-t2, φ = 0.005472 rad, Δ = −30 %, q₁(0) = 1.2 rad"));
        QCOMPARE(sa::describeDifference(base, run, sa::Wording::Keys),
                 sa::describeDifference(base, run));
    }

    void gainsByTheirNamesOtherFieldsBySection() {
        const sa::Scenario base;
        sa::Scenario run = base;
        run.control.reaching.k01 = 10.0;
        QCOMPARE(sa::describeDifference(base, run), std::string("nftsmc-t2, k01 = 10"));

        run = base;
        run.control.controller.kind = sa::ControllerKind::Fsmc;
        run.uncertainty.percent = 20.0;
        QCOMPARE(sa::describeDifference(base, run), std::string("fsmc, uncertainty.percent = 20"));

        // The law's own settings come first, whatever the file order.
        run = base;
        run.disturbance.amplitude = 0.5;
        run.control.nftsmc.beta = 1.25;
        run.control.controller.switching = sa::SwitchingKind::Sign;
        run.plant.kind = sa::PlantKind::Analytic;
        run.uncertainty.scaleLengths = true;
        QCOMPARE(sa::describeDifference(base, run),
                 std::string("nftsmc-t2, switching = sign, beta = 1.25, "
                             "uncertainty.scaleLengths = on, plant.kind = analytic, "
                             "disturbance.amplitude = 0.5"));
    }

    void numbersReadBackExactly() {
        const sa::Scenario base;
        sa::Scenario run = base;
        run.control.reaching.k01 = 5.000000000000001;  // one ulp-ish above 5: must not read "5"
        QCOMPARE(sa::describeDifference(base, run),
                 std::string("nftsmc-t2, k01 = 5.000000000000001"));
        run.control.reaching.k01 = 0.1;
        QCOMPARE(sa::describeDifference(base, run), std::string("nftsmc-t2, k01 = 0.1"));
    }

    void whatTheLawDoesNotReadIsLeftOut() {
        const sa::Scenario base;
        sa::Scenario run = base;
        run.control.controller.kind = sa::ControllerKind::Smc;
        run.control.nftsmc.k1 = 3.0;  // nftsmc's surface: smc does not read it
        run.fuzzy = sa::FuzzyModelParams{};
        run.control.tsmc.b = 7.0;         // another law's gain
        run.control.linear.lambda = 4.0;  // smc's own
        QCOMPARE(sa::describeDifference(base, run), std::string("smc, lambda = 4"));

        // sta has no reaching law: its switching function and boundary layer do nothing.
        run = base;
        run.control.controller.kind = sa::ControllerKind::Sta;
        run.control.controller.switching = sa::SwitchingKind::Sign;
        run.control.controller.boundaryLayer = 0.02;
        run.control.reaching.k01 = 9.0;
        QCOMPARE(sa::describeDifference(base, run), std::string("sta"));
    }

    void theFuzzyModelCountsForTheLawOnIt() {
        const sa::Scenario base;
        sa::Scenario run = base;
        const auto f = sa::FuzzyModelParams::fields();
        QVERIFY(!f.empty());
        const sa::Field<sa::FuzzyModelParams>& first = f[0];
        const double v = first.get(run.fuzzy);
        first.set(run.fuzzy, first.isFlag() ? 1.0 - v : v * 0.5 + (v == 0.0 ? 1.0 : 0.0));
        QVERIFY(run.fuzzy != base.fuzzy);
        const std::string name = "fuzzy." + std::string(first.info.name);
        QVERIFY2(sa::describeDifference(base, run).starts_with("nftsmc-t2, " + name + " = "),
                 sa::describeDifference(base, run).c_str());
        run.control.controller.kind = sa::ControllerKind::Nftsmc;  // exact model
        QCOMPARE(sa::describeDifference(base, run), std::string("nftsmc"));
    }

    void aChangeIsNamedWithoutTheLawUnlessTheLawChanged() {
        const sa::Scenario before;
        sa::Scenario after = before;
        QCOMPARE(sa::describeChange(before, after), std::string());
        after.control.reaching.k01 = 10.0;
        after.control.controller.switching = sa::SwitchingKind::Sign;
        QCOMPARE(sa::describeChange(before, after), std::string("switching = sign, k01 = 10"));
        after = before;
        after.control.controller.kind = sa::ControllerKind::Fsmc;
        QCOMPARE(sa::describeChange(before, after), std::string("controller = fsmc"));
        after.disturbance.amplitude = 3.0;
        QCOMPARE(sa::describeChange(before, after),
                 std::string("controller = fsmc, disturbance.amplitude = 3"));
        // A gain of a law that does not run is no change of the run.
        after = before;
        after.control.controller.kind = sa::ControllerKind::Smc;
        sa::Scenario smcAgain = after;
        smcAgain.control.nftsmc.k1 = 3.0;
        QCOMPARE(sa::describeChange(after, smcAgain), std::string());
    }

    void aGainNameIsUniqueAmongTheSectionsALawReads() {
        // Why gains may go without their section: no law reads two fields of one name.
        for (const sa::ControllerEntry& law : sa::controllers()) {
            std::multiset<std::string> names;
            sa::visitSections([&](auto section) {
                const sa::ControlSections control = sa::controlSectionOf(section);
                const bool own = section.name == "controller" ||
                                 (sa::isGainSection(control) && law.reads(control));
                if (!own) return;
                using T = std::remove_cvref_t<decltype(section.in(std::declval<sa::Scenario&>()))>;
                for (const auto& f : T::fields()) names.insert(std::string(f.info.name));
                for (const auto& c : T::choices()) names.insert(std::string(c.name));
            });
            for (const std::string& n : names)
                QVERIFY2(names.count(n) == 1, (std::string(law.name) + ": " + n).c_str());
        }
    }
};

QTEST_APPLESS_MAIN(TestScenarioDifference)
#include "test_scenario_difference.moc"
