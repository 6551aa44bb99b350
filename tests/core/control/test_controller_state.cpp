// Every law's internal state goes out (saveState) and back in (loadState) exactly: a law
// loaded with another's state computes and adapts as that one does (docs/model.md §8).
#include <QTest>

#include <cmath>
#include <stdexcept>

#include "control/Controller.h"
#include "control/ControllerRegistry.h"
#include "dynamics/NominalModel.h"
#include "fuzzy/FuzzyNominalModel.h"

namespace {

std::shared_ptr<const sa::NominalModel> modelFor(sa::ControllerKind law) {
    if (sa::usesFuzzyModel(law))
        return std::make_shared<sa::FuzzyNominalModel>(sa::ArmParams{}, sa::FuzzyModelParams{});
    return std::make_shared<sa::ExactNominalModel>(sa::ArmParams{});
}

// A made-up trajectory: the law's state moves along it without any plant.
sa::ArmState stateAt(int k) {
    const double t = 1e-3 * k;
    return {sa::Vec2(0.2 + 0.1 * std::sin(3 * t), 0.8 - 0.2 * std::cos(2 * t)),
            sa::Vec2(0.3 * std::cos(3 * t), 0.4 * std::sin(2 * t))};
}
sa::ReferenceSample referenceAt(int k) {
    const double t = 1e-3 * k;
    return {sa::Vec2(std::sin(t), std::cos(t)), sa::Vec2(std::cos(t), -std::sin(t)),
            sa::Vec2(-std::sin(t), -std::cos(t))};
}

// compute() then advance() at step k, as the loop does; returns the torque.
sa::Vec2 stepLaw(sa::Controller& c, int k) {
    const sa::ControlOutput out = c.compute(stateAt(k), referenceAt(k), 1e-3 * k);
    c.advance(stateAt(k), referenceAt(k), out.torque, 1e-3);
    return out.torque;
}

}  // namespace

class TestControllerState : public QObject {
    Q_OBJECT
  private slots:
    void everyLawCarriesItsState() {
        for (const sa::ControllerEntry& law : sa::controllers()) {
            const std::string name(law.name);
            sa::ControlParams p;
            p.controller.kind = law.kind;
            auto a = sa::makeController(p, modelFor(law.kind));
            const std::vector<double> initial = a->saveState();
            // The registry says which laws have state; only those save numbers.
            QVERIFY2(initial.empty() == law.stateName.empty(), name.c_str());
            for (int k = 0; k < 500; ++k) stepLaw(*a, k);
            const std::vector<double> saved = a->saveState();
            if (!law.stateName.empty()) QVERIFY2(saved != initial, name.c_str());

            auto b = sa::makeController(p, modelFor(law.kind));
            b->loadState(saved);
            QVERIFY2(b->saveState() == saved, name.c_str());
            QVERIFY2(b->stateNorm() == a->stateNorm(), name.c_str());
            for (int k = 500; k < 800; ++k) {
                const sa::Vec2 ta = stepLaw(*a, k), tb = stepLaw(*b, k);
                QVERIFY2(ta == tb,
                         (name + ": torque differs at step " + std::to_string(k)).c_str());
            }
            QVERIFY2(a->saveState() == b->saveState(), name.c_str());

            // reset() after a load is the state of t = 0 again.
            b->reset();
            QVERIFY2(b->saveState() == initial, name.c_str());
            // A state of the wrong size is refused, and the law keeps its own.
            std::vector<double> wrong = saved;
            wrong.push_back(1.0);
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument, b->loadState(wrong));
            QVERIFY2(b->saveState() == initial, name.c_str());
        }
    }
};

QTEST_APPLESS_MAIN(TestControllerState)
#include "test_controller_state.moc"
