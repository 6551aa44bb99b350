// The fuzzy nominal model against the exact model (docs/model.md §1) and its parameter table.
#include <QTest>

#include <algorithm>
#include <array>
#include <cmath>

#include "Tolerance.h"
#include "dynamics/NominalModel.h"
#include "fuzzy/FuzzyNominalModel.h"

namespace {
constexpr std::array<sa::TypeReducerKind, 6> kAll{
    sa::TypeReducerKind::Paper, sa::TypeReducerKind::KarnikMendel, sa::TypeReducerKind::EnhancedKM,
    sa::TypeReducerKind::Eiasc, sa::TypeReducerKind::NieTan,       sa::TypeReducerKind::Type1};
constexpr double kHalfPi = 1.5707963267948966;
}  // namespace

class TestFuzzyModel : public QObject {
    Q_OBJECT
  private slots:
    void exactAtEquilibriaWithZeroFootprint() {
        const sa::ArmParams arm{1.3, 0.7, 0.9, 1.1, 9.8};
        const sa::ArmModel exact(arm);
        for (int sets : {2, 3, 5, 7}) {
            for (sa::TypeReducerKind k : kAll) {
                sa::FuzzyModelParams p;
                p.setsPerJoint = sets;
                p.footprint = 0.0;
                p.reducer = k;
                const sa::FuzzyNominalModel model(arm, p);
                QCOMPARE(int(model.equilibria().size()), sets * sets);
                std::vector<sa::Firing> f;
                for (const sa::Vec2& q : model.equilibria()) {
                    model.firings(q, f);
                    int full = 0;
                    for (const auto& r : f) full += (r.lower == 1.0 && r.upper == 1.0);
                    QCOMPARE(full, 1);
                    const sa::Mat2 dM = model.inertia(q) - exact.inertia(q);
                    const sa::Vec2 dG = model.gravity(q) - exact.gravity(q);
                    QVERIFY2(dM.cwiseAbs().maxCoeff() < 1e-12,
                             "M̂ not exact at a rule's equilibrium");
                    QVERIFY2(dG.cwiseAbs().maxCoeff() < 1e-12,
                             "Ĝ not exact at a rule's equilibrium");
                }
            }
        }
    }

    void typeOneLimitIsTheBlendOfLocalLinearModels() {
        // fou = 0: the model is a type-1 Takagi–Sugeno blend, Ĝ(q) = Σ μ_ij(q) ℓ_ij(q) with
        // hat functions μ_ij of spacing w, and ℓ_ij the tangent of G at q_ij. Rebuilt here
        // with the Jacobian by central differences of the exact model.
        const sa::ArmParams arm{1.3, 0.7, 0.9, 1.1, 9.8};
        const sa::ArmModel exact(arm);
        const double h = 1e-5, d = 1.2;
        for (sa::TypeReducerKind k : kAll) {
            sa::FuzzyModelParams p;
            p.footprint = 0.0;
            p.setsPerJoint = 4;
            p.domain = d;
            p.reducer = k;
            const sa::FuzzyNominalModel model(arm, p);
            const double w = 2 * d / 3;
            for (const sa::Vec2& q :
                 {sa::Vec2(0.37, -0.81), sa::Vec2(-1.1, 0.05), sa::Vec2(1.5, -2.0)}) {
                const sa::Vec2 qc(std::clamp(q(0), -d, d), std::clamp(q(1), -d, d));
                sa::Vec2 want = sa::Vec2::Zero();
                double m12 = 0.0;
                for (int i = 0; i < 4; ++i) {
                    for (int j = 0; j < 4; ++j) {
                        const sa::Vec2 c(-d + i * w, -d + j * w);
                        const double mu = std::max(0.0, 1 - std::abs(qc(0) - c(0)) / w) *
                                          std::max(0.0, 1 - std::abs(qc(1) - c(1)) / w);
                        sa::Mat2 J;
                        for (int a = 0; a < 2; ++a) {
                            const sa::Vec2 e = sa::Vec2::Unit(a) * h;
                            J.col(a) = (exact.gravity(c + e) - exact.gravity(c - e)) / (2 * h);
                        }
                        want += mu * (exact.gravity(c) + J * (q - c));
                        m12 += mu * exact.inertia(c)(0, 1);
                    }
                }
                const sa::Vec2 got = model.gravity(q);
                SA_COMPARE_NEAR(got(0), want(0), 1e-8);
                SA_COMPARE_NEAR(got(1), want(1), 1e-8);
                SA_COMPARE_NEAR(model.inertia(q)(0, 1), m12, 1e-12);
            }
        }
    }

    void inertiaSymmetricPositiveDefinite() {
        const sa::ArmParams arm;
        for (sa::TypeReducerKind k : kAll) {
            for (double fou : {0.0, 0.2, 0.6, 0.9}) {
                sa::FuzzyModelParams p;
                p.reducer = k;
                p.footprint = fou;
                const sa::FuzzyNominalModel model(arm, p);
                for (int i = -20; i <= 20; ++i) {
                    for (int j = -20; j <= 20; ++j) {
                        const sa::Vec2 q(kHalfPi * i / 20.0, kHalfPi * j / 20.0);
                        const sa::Mat2 M = model.inertia(q);
                        QCOMPARE(M(0, 1), M(1, 0));
                        QVERIFY(M(0, 0) > 0.0);
                        QVERIFY(M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0) > 0.0);  // Sylvester
                    }
                }
            }
        }
    }

    void errorShrinksWithMoreSets() {
        const sa::ArmParams arm;
        for (sa::TypeReducerKind k : kAll) {
            sa::ModelError prev;
            for (int sets : {3, 5, 7}) {
                sa::FuzzyModelParams p;
                p.setsPerJoint = sets;
                p.reducer = k;
                const sa::ModelError e =
                    sa::approximationError(sa::FuzzyNominalModel(arm, p), arm, kHalfPi);
                QVERIFY(e.maxInertia > 0.0 && e.maxGravity > 0.0);
                if (sets > 3) {
                    QVERIFY(e.maxInertia < prev.maxInertia);
                    QVERIFY(e.rmsInertia < prev.rmsInertia);
                    QVERIFY(e.maxGravity < prev.maxGravity);
                    QVERIFY(e.rmsGravity < prev.rmsGravity);
                }
                prev = e;
            }
        }
    }

    void errorOfTheExactModelIsZero() {
        const sa::ArmParams arm;
        const sa::ModelError e = sa::approximationError(sa::ExactNominalModel(arm), arm, kHalfPi);
        QCOMPARE(e.maxInertia, 0.0);
        QCOMPARE(e.maxGravity, 0.0);
        QCOMPARE(e.rmsGravity, 0.0);
    }

    void coriolisOnlyWhenAsked() {
        const sa::ArmParams arm;
        const sa::Vec2 q(0.4, -0.3), dq(1.2, -0.7);
        sa::FuzzyModelParams p;
        QCOMPARE(sa::FuzzyNominalModel(arm, p).coriolisTimesVelocity(q, dq),
                 sa::Vec2::Zero().eval());
        p.exactCoriolis = true;
        const sa::Vec2 want = sa::ArmModel(arm).coriolis(q, dq) * dq;
        const sa::Vec2 got = sa::FuzzyNominalModel(arm, p).coriolisTimesVelocity(q, dq);
        QCOMPARE(got(0), want(0));
        QCOMPARE(got(1), want(1));
    }

    void validation() {
        sa::FuzzyModelParams p;
        sa::validate(p, "fuzzy");
        p.setsPerJoint = 8;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "fuzzy"), "fuzzy.setsPerJoint");
        SA_EXPECT_FIELD_ERROR(sa::FuzzyNominalModel(sa::ArmParams{}, p), "fuzzy.setsPerJoint");
        p.setsPerJoint = 1;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "fuzzy"), "fuzzy.setsPerJoint");
        p = {};
        p.footprint = 0.95;
        SA_EXPECT_FIELD_ERROR(sa::FuzzyNominalModel(sa::ArmParams{}, p), "fuzzy.footprint");
        p.footprint = -0.1;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "fuzzy"), "fuzzy.footprint");
        p = {};
        p.domain = 0.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "fuzzy"), "fuzzy.domain");
        p.domain = 3.2;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "fuzzy"), "fuzzy.domain");
        p.domain = 3.14159265358979;
        sa::validate(p, "fuzzy");
    }

    void reducerChoice() {
        const auto* c = sa::findChoice<sa::FuzzyModelParams>("reducer");
        QVERIFY(c != nullptr);
        QCOMPARE(int(c->options.size()), 6);
        sa::FuzzyModelParams p;
        QCOMPARE(QString::fromUtf8(c->get(p).data(), int(c->get(p).size())), QString("paper"));
        QVERIFY(c->set(p, "eiasc"));
        QVERIFY(p.reducer == sa::TypeReducerKind::Eiasc);
        QVERIFY(!c->set(p, "centroid"));
        QVERIFY(p.reducer == sa::TypeReducerKind::Eiasc);
        for (const auto& f : sa::FuzzyModelParams::fields()) QVERIFY(!f.info.needsReset);
        QVERIFY(!c->needsReset);
    }
};

QTEST_APPLESS_MAIN(TestFuzzyModel)
#include "test_fuzzy_model.moc"
