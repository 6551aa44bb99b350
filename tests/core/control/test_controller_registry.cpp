// The registry of controllers: every entry builds its law, names round-trip, the model
// flag and the listed sections agree with the rest of the program.
#include <QTest>

#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>

#include "ClosedLoop.h"
#include "control/Controller.h"
#include "control/ControllerRegistry.h"
#include "fuzzy/FuzzyNominalModel.h"
#include "sim/FieldPath.h"
#include "sim/Scenario.h"

namespace {

QString qstr(std::string_view s) {
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

/// The model the Simulation builds for a law: the fuzzy one when the entry says so.
std::shared_ptr<const sa::NominalModel> modelFor(const sa::ControllerEntry& e,
                                                 const sa::Scenario& s) {
    if (e.fuzzyModel) return std::make_shared<sa::FuzzyNominalModel>(s.arm, s.fuzzy);
    return std::make_shared<sa::ExactNominalModel>(s.arm);
}

/// The sections of a scenario that lie inside its ControlParams.
std::set<std::string_view> controlSections() {
    std::set<std::string_view> out;
    const sa::Scenario s;
    const auto* begin = reinterpret_cast<const char*>(&s.control);
    sa::visitSections([&](auto section) {
        const auto* at = reinterpret_cast<const char*>(&section.in(s));
        const std::less<const char*> before;
        if (!before(at, begin) && before(at, begin + sizeof s.control)) out.insert(section.name);
    });
    return out;
}

}  // namespace

class TestControllerRegistry : public QObject {
    Q_OBJECT
  private slots:
    void everyEntryBuildsItsLaw() {
        QVERIFY(!sa::controllers().empty());
        const sa::ArmState x{{0.3, -0.4}, {0.7, -1.1}};
        for (const sa::ControllerEntry& e : sa::controllers()) {
            sa::Scenario s;
            s.control.controller.kind = e.kind;
            QVERIFY2(e.make != nullptr, e.name.data());
            const auto c = e.make(s.control, modelFor(e, s));
            QVERIFY2(c != nullptr, e.name.data());
            QVERIFY2(c->kind() == e.kind, e.name.data());
            QVERIFY(sa::makeController(s.control, modelFor(e, s))->kind() == e.kind);
            const sa::ControlOutput out = c->compute(x, sa::test::paperSine(0.9), 0.9);
            QVERIFY2(out.torque.allFinite() && out.torque.norm() > 0.0, e.name.data());
            if (e.modelFree)  // it reads no model, so it needs none
                QVERIFY(
                    e.make(s.control, nullptr)->compute(x, sa::test::paperSine(0.9), 0.9).torque ==
                    out.torque);
            else
                QVERIFY_THROWS_EXCEPTION(std::invalid_argument, e.make(s.control, nullptr));
        }
        sa::ControlParams p;
        p.controller.kind = static_cast<sa::ControllerKind>(99);
        QVERIFY_THROWS_EXCEPTION(
            std::invalid_argument,
            sa::makeController(p, std::make_shared<sa::ExactNominalModel>(sa::ArmParams{})));
    }
    void namesRoundTrip() {
        std::set<std::string_view> names;
        for (std::size_t i = 0; i < sa::controllers().size(); ++i) {
            const sa::ControllerEntry& e = sa::controllers()[i];
            QVERIFY(!e.name.empty());
            QVERIFY2(!e.title.empty(), e.name.data());
            QVERIFY2(names.insert(e.name).second, e.name.data());  // no name twice
            QCOMPARE(qstr(sa::toString(e.kind)), qstr(e.name));
            sa::ControllerKind parsed{};
            QVERIFY(sa::parseController(e.name, parsed));
            QVERIFY(parsed == e.kind);
            QCOMPARE(sa::findController(e.name), &e);
            QCOMPARE(&sa::controllerEntry(e.kind), &e);
            QCOMPARE(qstr(sa::controllerNames()[i]), qstr(e.name));
            QVERIFY(sa::allControllers()[i] == e.kind);
        }
        QCOMPARE(sa::controllerNames().size(), sa::controllers().size());
        QCOMPARE(sa::allControllers().size(), sa::controllers().size());
        const auto stranger = static_cast<sa::ControllerKind>(99);
        QCOMPARE(qstr(sa::toString(stranger)), QString("?"));
        QVERIFY(!sa::usesFuzzyModel(stranger));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sa::controllerEntry(stranger));
        QVERIFY(sa::findController("pid") == nullptr);
        sa::ControllerKind unchanged = sa::ControllerKind::Smc;
        QVERIFY(!sa::parseController("NFTSMC", unchanged));
        QVERIFY(unchanged == sa::ControllerKind::Smc);
    }
    void theKindChoiceOffersTheRegistry() {
        const auto* kind = sa::findChoice<sa::ControllerChoice>("kind");
        QVERIFY(kind);
        QCOMPARE(kind->options.size(), sa::controllers().size());
        for (const sa::ControllerEntry& e : sa::controllers()) {
            sa::ControllerChoice c;
            QVERIFY(kind->set(c, e.name));
            QVERIFY(c.kind == e.kind);
            QCOMPARE(qstr(kind->get(c)), qstr(e.name));
        }
    }
    void usesFuzzyModelAgreesWithTheEntry() {
        for (const sa::ControllerEntry& e : sa::controllers())
            QCOMPARE(sa::usesFuzzyModel(e.kind), e.fuzzyModel);
    }
    void everyListedSectionExists() {
        const std::set<std::string_view> control = controlSections();
        QVERIFY(control.count("controller") && control.count("reaching"));
        QVERIFY(!control.count("arm") && !control.count("fuzzy"));
        // One bit per section of ControlParams, and none outside it.
        std::uint32_t all = 0;
        sa::visitSections([&](auto section) {
            const sa::ControlSections bit = sa::controlSectionOf(section);
            const std::string what(section.name);
            QVERIFY2(bit.empty() != bool(control.count(section.name)), what.c_str());
            QVERIFY2((bit.bits & (bit.bits - 1)) == 0, what.c_str());  // one bit at most
            QVERIFY2((all & bit.bits) == 0, what.c_str());
            all |= bit.bits;
        });
        const sa::ControlSections controller = sa::sectionsOf<&sa::ControlParams::controller>();
        for (const sa::ControllerEntry& e : sa::controllers()) {
            QVERIFY2(!e.sections.empty(), e.name.data());
            QVERIFY2((e.sections.bits & ~all) == 0, e.name.data());  // sections of ControlParams
            QVERIFY2(!e.reads(controller), e.name.data());           // every law reads that one
            QVERIFY(sa::isGainSection(e.sections));
        }
        // Every gain section of ControlParams is read by some law.
        sa::visitSections([&](auto section) {
            const sa::ControlSections bit = sa::controlSectionOf(section);
            if (!bit.empty() && bit != controller)
                QVERIFY2(sa::isGainSection(bit), section.name.data());
        });
        QVERIFY(!sa::isGainSection(controller));
        QVERIFY(!sa::isGainSection({}));
    }
    void everyTunableGainIsAFieldOfASectionTheLawReads() {
        for (const sa::ControllerEntry& e : sa::controllers()) {
            QVERIFY2(!e.tunableGains().empty(), e.name.data());
            for (const sa::ControlGain& g : e.tunableGains()) {
                QVERIFY2(e.reads(g.section) ||
                             g.section == sa::sectionsOf<&sa::ControlParams::controller>(),
                         e.name.data());
                QVERIFY2(sa::scenarioField(g).has_value(), e.name.data());
            }
            // Nothing after the first empty slot: tunableGains() would not see it.
            for (std::size_t i = e.tunableGains().size(); i < e.tunable.size(); ++i)
                QVERIFY2(!e.tunable[i].member, e.name.data());
        }
        const sa::ControlGain k1 = sa::gainOf<&sa::NftsmcParams::k1>();
        QCOMPARE(QString::fromStdString(sa::scenarioField(k1)->path), QString("nftsmc.k1"));
    }
    void thePapersLawsKeepTheirNames() {
        // Scenario files name these; more laws may follow them, none may move.
        const char* names[] = {"nftsmc-t2", "nftsmc", "fsmc", "tsmc", "ntsmc", "smc", "ctc"};
        QVERIFY(sa::controllers().size() >= std::size(names));
        for (std::size_t i = 0; i < std::size(names); ++i)
            QCOMPARE(qstr(sa::controllers()[i].name), QString(names[i]));
        // Only the paper's own law runs on the type-2 fuzzy model.
        for (std::size_t i = 0; i < std::size(names); ++i)
            QCOMPARE(sa::controllers()[i].fuzzyModel, i == 0);
    }
};

QTEST_APPLESS_MAIN(TestControllerRegistry)
#include "test_controller_registry.moc"
