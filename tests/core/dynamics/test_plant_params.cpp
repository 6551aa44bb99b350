// PlantKind names, the plant's parameter table, its validation errors and makePlant.
#include <QTest>

#include "Tolerance.h"
#include "dynamics/AnalyticPlant.h"
#include "dynamics/BulletPlant.h"
#include "dynamics/Plant.h"

namespace {
QString qs(std::string_view s) {
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}
}  // namespace

class TestPlantParams : public QObject {
    Q_OBJECT
  private slots:
    void kindsRoundTrip() {
        for (sa::PlantKind k :
             {sa::PlantKind::Bullet, sa::PlantKind::Analytic, sa::PlantKind::Paper}) {
            sa::PlantKind parsed = sa::PlantKind::Bullet;
            QVERIFY(sa::parsePlantKind(sa::toString(k), parsed));
            QVERIFY(parsed == k);
        }
        QCOMPARE(qs(sa::toString(sa::PlantKind::Bullet)), QString("bullet"));
        QCOMPARE(qs(sa::toString(sa::PlantKind::Analytic)), QString("analytic"));
        QCOMPARE(qs(sa::toString(sa::PlantKind::Paper)), QString("paper"));
    }

    void unknownKindRefused() {
        for (std::string_view s : {"", "Bullet", "rk4", "paper "}) {
            sa::PlantKind out = sa::PlantKind::Analytic;
            QVERIFY(!sa::parsePlantKind(s, out));
            QVERIFY(out == sa::PlantKind::Analytic);
        }
    }

    void substepsRow() {
        const auto* f = sa::findField<sa::PlantParams>("substeps");
        QVERIFY(f != nullptr);
        QVERIFY(f->info.integer);
        QVERIFY(f->info.needsReset);
        QCOMPARE(f->info.range.min, 1.0);
        QCOMPARE(f->info.range.max, 100.0);
        QCOMPARE(qs(f->info.doc), QString("integrator steps per control period"));
        sa::PlantParams p;
        f->set(p, 7.0);
        QCOMPARE(p.substeps, 7);
        QCOMPARE(f->get(p), 7.0);
    }

    void bulletRK4Row() {
        const auto* f = sa::findField<sa::PlantParams>("bulletRK4");
        QVERIFY(f != nullptr);
        QVERIFY(f->isFlag());
        QVERIFY(f->info.needsReset);
        sa::PlantParams p;
        QCOMPARE(f->get(p), 0.0);
        f->set(p, 1.0);
        QVERIFY(p.bulletRK4);
        p.kind = sa::PlantKind::Bullet;
        const auto plant = sa::makePlant(p, sa::ArmParams{});
        QVERIFY(dynamic_cast<const sa::BulletPlant&>(*plant).usesRK4());
    }

    void kindChoice() {
        const auto* c = sa::findChoice<sa::PlantParams>("kind");
        QVERIFY(c != nullptr);
        QVERIFY(c->needsReset);
        QCOMPARE(QString::fromStdString(sa::joinOptions(c->options)),
                 QString("bullet, analytic, paper"));
        sa::PlantParams p;
        QCOMPARE(qs(c->get(p)), QString("bullet"));
        QVERIFY(c->set(p, "paper"));
        QVERIFY(p.kind == sa::PlantKind::Paper);
        QVERIFY(!c->set(p, "euler"));
        QVERIFY(p.kind == sa::PlantKind::Paper);
    }

    void validation() {
        sa::validate(sa::PlantParams{}, "plant");
        sa::PlantParams p;
        p.substeps = 0;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "plant"), "plant.substeps");
        try {
            sa::validate(p, "plant");
        } catch (const sa::ValidationError& e) {
            QCOMPARE(QString(e.what()), QString("plant.substeps = 0: must lie in [1, 100]"));
        }
        p.substeps = 101;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "plant"), "plant.substeps");
        p.substeps = 100;
        sa::validate(p, "plant");
    }

    void makePlantBuildsEachKind() {
        const sa::ArmParams arm{1.1, 1.1, 1.0, 1.0, 9.8};
        sa::PlantParams p;
        p.substeps = 3;
        p.kind = sa::PlantKind::Bullet;
        auto bullet = sa::makePlant(p, arm);
        QCOMPARE(qs(bullet->name()), QString("bullet"));
        const auto* b = dynamic_cast<const sa::BulletPlant*>(bullet.get());
        QVERIFY(b != nullptr);
        QCOMPARE(b->substeps(), 3);
        QVERIFY(!b->usesRK4());
        QCOMPARE(b->arm().m1, 1.1);
        p.kind = sa::PlantKind::Analytic;
        auto analytic = sa::makePlant(p, arm);
        const auto* a = dynamic_cast<const sa::AnalyticPlant*>(analytic.get());
        QVERIFY(a != nullptr);
        QVERIFY(a->model().coriolisForm() == sa::CoriolisForm::Correct);
        QCOMPARE(a->substeps(), 3);
        QCOMPARE(a->model().params().m2, 1.1);
        p.kind = sa::PlantKind::Paper;
        auto paper = sa::makePlant(p, arm);
        const auto* pp = dynamic_cast<const sa::AnalyticPlant*>(paper.get());
        QVERIFY(pp != nullptr);
        QVERIFY(pp->model().coriolisForm() == sa::CoriolisForm::AsPrinted);
        QCOMPARE(qs(paper->name()), QString("paper (as printed)"));
    }

    void badSubstepsRefusedEverywhere() {
        sa::PlantParams p;
        p.substeps = 0;
        SA_EXPECT_FIELD_ERROR(sa::makePlant(p, sa::ArmParams{}), "plant.substeps");
        SA_EXPECT_FIELD_ERROR(sa::BulletPlant(sa::ArmParams{}, 0), "plant.substeps");
        SA_EXPECT_FIELD_ERROR(sa::AnalyticPlant(sa::ArmParams{}, sa::CoriolisForm::Correct, 101),
                              "plant.substeps");
    }
};

QTEST_APPLESS_MAIN(TestPlantParams)
#include "test_plant_params.moc"
