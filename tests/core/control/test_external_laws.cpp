// Laws registered at run time: the registry, the scenario's choice and its fields take
// them as they take a built-in law, and the table's own laws stay as they were.
#include <QTest>

#include <memory>
#include <stdexcept>
#include <string>

#include "control/Controller.h"
#include "control/ControllerRegistry.h"
#include "control/ExternalLaws.h"
#include "run/Runner.h"
#include "sim/FieldPath.h"
#include "sim/Scenario.h"

namespace {

/// Γ = −k e: the law's one gain from ControlParams::external, its calls counted.
class Proportional final : public sa::Controller {
  public:
    Proportional(sa::ControllerKind kind, double k, int* calls)
        : kind_(kind), k_(k), calls_(calls) {}
    sa::ControlOutput compute(const sa::ArmState& x, const sa::ReferenceSample& r,
                              double) const override {
        ++*calls_;
        sa::ControlOutput out;
        out.torque = -k_ * (x.q - r.q);
        return out;
    }
    void setParams(const sa::ControlParams&) override {}
    sa::ControllerKind kind() const override { return kind_; }

  private:
    sa::ControllerKind kind_;
    double k_;
    int* calls_;
};

int calls = 0;
double lastGain = 0.0;

sa::ControllerKind registerProportional(const std::string& name) {
    return sa::registerExternalLaw(
        name, "proportional", {{.name = "k", .lo = 1.0, .hi = 1000.0, .value = 50.0}},
        [](const sa::ControlParams& p) {
            lastGain = p.external.values[0];
            return std::make_unique<Proportional>(p.controller.kind, lastGain, &calls);
        });
}

}  // namespace

class TestExternalLaws : public QObject {
    Q_OBJECT

  private slots:
    void aLawGetsAKindPastTheTable() {
        const std::size_t builtIn = sa::controllers().size();
        const sa::ControllerKind k = registerProportional("p-law");
        QVERIFY(static_cast<std::size_t>(k) >= builtIn);
        QCOMPARE(sa::controllers().size(), builtIn);  // `all` is still the table's laws
        QCOMPARE(sa::controllerNames().size(), builtIn);
        QVERIFY(sa::isExternal(k));
        QVERIFY(!sa::isExternal(sa::ControllerKind::Ctc));
        QCOMPARE(std::string(sa::toString(k)), std::string("p-law"));
        sa::ControllerKind parsed{};
        QVERIFY(sa::parseController("p-law", parsed));
        QVERIFY(parsed == k);
        QCOMPARE(sa::findController("p-law"), &sa::controllerEntry(k));
        QVERIFY(registerProportional("p-law") == k);  // registered anew: the same kind
    }

    void aBuiltInNameIsRefused() {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, registerProportional("ctc"));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, registerProportional(""));
    }

    void itsGainIsAScenarioField() {
        const sa::ControllerKind k = registerProportional("p-field");
        const auto f = sa::findScenarioField("p-field.k");
        QVERIFY(f);
        QCOMPARE(f->info.range.min, 1.0);
        QCOMPARE(f->info.range.max, 1000.0);
        sa::Scenario s;
        QCOMPARE(f->get(s), 50.0);  // a scenario running another law reads the registered value
        s.control.controller.kind = k;
        f->set(s, 80.0);
        QCOMPARE(s.control.external.values[0], 80.0);
        QCOMPARE(f->get(s), 80.0);
        const auto tunable = sa::controllerEntry(k).tunableGains();
        QCOMPARE(tunable.size(), std::size_t(1));
        const auto same = sa::scenarioField(tunable[0]);
        QVERIFY(same);
        QCOMPARE(same->path, std::string("p-field.k"));
        QVERIFY(!sa::findScenarioField("p-field.nosuch"));
    }

    void aRunCallsTheFactoryAndTheLawEachStep() {
        const sa::ControllerKind k = registerProportional("p-run");
        sa::Scenario s;
        s.plant.kind = sa::PlantKind::Analytic;
        s.loop.duration = 0.1;
        s.control.controller.kind = k;
        s.control.external.values[0] = 120.0;
        calls = 0;
        const sa::RunResult r = sa::simulate(s);
        QCOMPARE(lastGain, 120.0);
        QCOMPARE(long(calls), r.steps);
        QVERIFY(r.steps > 0);
    }
};

QTEST_APPLESS_MAIN(TestExternalLaws)
#include "test_external_laws.moc"
