// The fast paths of the fuzzy nominal model: linearWeights against defuzzify and a hand
// computation of eq. (1)-(2), and evaluate() against inertia(), gravity() and
// coriolisTimesVelocity(), which reduce every entry on its own.
#include <QTest>

#include <array>
#include <numeric>
#include <stdexcept>

#include "Tolerance.h"
#include "fuzzy/FuzzyNominalModel.h"

namespace {
constexpr std::array<sa::TypeReducerKind, 6> kKinds{
    sa::TypeReducerKind::Paper, sa::TypeReducerKind::KarnikMendel, sa::TypeReducerKind::EnhancedKM,
    sa::TypeReducerKind::Eiasc, sa::TypeReducerKind::NieTan,       sa::TypeReducerKind::Type1};

bool isLinear(sa::TypeReducerKind k) {
    return k == sa::TypeReducerKind::Paper || k == sa::TypeReducerKind::NieTan ||
           k == sa::TypeReducerKind::Type1;
}

double dot(const std::vector<double>& w, const std::vector<double>& y) {
    return std::inner_product(w.begin(), w.end(), y.begin(), 0.0);
}
}  // namespace

class TestFuzzyEvaluate : public QObject {
    Q_OBJECT
  private slots:
    void paperWeightsByHand() {
        // docs/model.md §3 vector A with the crisp consequents Yl: eq. (1)-(2) written out.
        const std::vector<double> y{-1, -.5, 0, .5, 1}, L{.1, .4, .6, .2, .05},
            U{.3, .7, .9, .5, .2};
        std::vector<double> w(5);
        QVERIFY(sa::linearWeights(sa::TypeReducerKind::Paper, L, U, w));
        const double sL = 1.35, sU = 2.6;
        const double yl = (-.1 - .2 + 0 + .1 + .05) / sL, yr = (-.3 - .35 + 0 + .25 + .2) / sU;
        SA_COMPARE_NEAR(dot(w, y), 0.5 * (yl + yr), 1e-15);
        SA_COMPARE_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 1.0, 1e-15);
    }

    void weightsReproduceDefuzzify() {
        const std::vector<double> y{-4.5, -3.5, -2.5, -1.5, -.5, .5, 1.5, 2.5, 3.5, 4.5};
        const std::vector<double> L{.05, .1, .2, .35, .5, .45, .3, .2, .1, .05};
        std::vector<double> U(L);
        for (double& u : U) u += 0.25;
        const std::vector<double> zero(L.size(), 0.0);
        for (sa::TypeReducerKind k : kKinds) {
            std::vector<double> w(L.size(), -7.0);
            if (!isLinear(k)) {
                QVERIFY(!sa::linearWeights(k, L, U, w));
                QCOMPARE(w.front(), -7.0);  // untouched
                continue;
            }
            QVERIFY(sa::linearWeights(k, L, U, w));
            SA_COMPARE_NEAR(dot(w, y), sa::defuzzify(k, y, y, L, U), 1e-14);
            // Every lower firing zero: the paper's fallback to the upper firings.
            QVERIFY(sa::linearWeights(k, zero, U, w));
            SA_COMPARE_NEAR(dot(w, y), sa::defuzzify(k, y, y, zero, U), 1e-14);
            // No rule fires: 0 by definition, as defuzzify.
            QVERIFY(sa::linearWeights(k, zero, zero, w));
            for (double v : w) QCOMPARE(v, 0.0);
            QCOMPARE(sa::defuzzify(k, y, y, zero, zero), 0.0);
        }
    }

    void weightsRefuseMismatchedLengths() {
        const std::vector<double> L{.1, .2}, U{.3};
        std::vector<double> w(2);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 sa::linearWeights(sa::TypeReducerKind::Paper, L, U, w));
        std::vector<double> shortW(1);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 sa::linearWeights(sa::TypeReducerKind::Paper, L, L, shortW));
    }

    void evaluateMatchesTheEntryWisePath() {
        const sa::ArmParams arm{1.3, 0.8, 1.1, 0.9, 9.8};
        for (sa::TypeReducerKind k : kKinds)
            for (int sets : {2, 3, 5, 7})
                for (double fou : {0.0, 0.2, 0.9})
                    for (bool coriolis : {false, true}) {
                        sa::FuzzyModelParams p;
                        p.setsPerJoint = sets;
                        p.footprint = fou;
                        p.reducer = k;
                        p.exactCoriolis = coriolis;
                        const sa::FuzzyNominalModel model(arm, p);
                        for (int i = 0; i < 41; ++i) {
                            // Inside and beyond the domain (the memberships clamp there).
                            const sa::Vec2 q(-2.0 + 0.1 * i, 1.9 - 0.095 * i), dq(0.7, -1.1);
                            const sa::NominalTerms t = model.evaluate(q, dq);
                            const sa::Mat2 M = model.inertia(q);
                            const sa::Vec2 G = model.gravity(q);
                            const sa::Vec2 C = model.coriolisTimesVelocity(q, dq);
                            for (int r = 0; r < 2; ++r) {
                                for (int c = 0; c < 2; ++c)
                                    SA_COMPARE_NEAR(t.inertia(r, c), M(r, c), 1e-12);
                                SA_COMPARE_NEAR(t.gravity(r), G(r), 1e-12);
                                SA_COMPARE_NEAR(t.coriolis(r), C(r), 1e-12);
                            }
                        }
                    }
    }

    void exactModelEvaluateIsItsThreeTerms() {
        const sa::ArmParams arm;
        const sa::ExactNominalModel model(arm);
        const sa::Vec2 q(0.4, -0.3), dq(1.2, -0.7);
        const sa::NominalTerms t = model.evaluate(q, dq);
        QCOMPARE(t.inertia, model.inertia(q));
        QCOMPARE(t.coriolis, model.coriolisTimesVelocity(q, dq));
        QCOMPARE(t.gravity, model.gravity(q));
    }
};

QTEST_APPLESS_MAIN(TestFuzzyEvaluate)
#include "test_fuzzy_evaluate.moc"
