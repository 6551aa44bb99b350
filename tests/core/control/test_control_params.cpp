// The gain tables and the switching names: defaults valid, every refusal names its field.
#include <QTest>

#include "Tolerance.h"
#include "control/ControlParams.h"
#include "control/ControllerRegistry.h"
#include "control/SwitchingFunction.h"
#include "params/Param.h"

namespace {

/// Every field of T has a name, a symbol, a doc with an equation or a formula, and
/// its default lies in its own range.
template <class T>
void checkTable(const char* section) {
    const T defaults{};
    QVERIFY(!T::fields().empty());
    for (const auto& f : T::fields()) {
        QVERIFY2(!f.info.name.empty(), section);
        QVERIFY2(!f.info.doc.empty(), std::string(f.info.name).c_str());
        QVERIFY2(f.info.range.contains(f.get(defaults)), std::string(f.info.name).c_str());
    }
    sa::validate(defaults, section);
}

}  // namespace

class TestControlParams : public QObject {
    Q_OBJECT
  private slots:
    void switchingNamesRoundTrip() {
        for (const char* n : {"sign", "sat", "tanh"}) {
            sa::SwitchingKind k = sa::SwitchingKind::Sign;
            QVERIFY(sa::parseSwitching(n, k));
            QCOMPARE(QString::fromUtf8(sa::toString(k).data(), sa::toString(k).size()), QString(n));
        }
        sa::SwitchingKind k = sa::SwitchingKind::Tanh;
        QVERIFY(!sa::parseSwitching("saturation", k));
        QVERIFY(k == sa::SwitchingKind::Tanh);
    }
    void choicesSetAndGet() {
        sa::ControllerChoice c;
        const auto* kind = sa::findChoice<sa::ControllerChoice>("kind");
        const auto* sw = sa::findChoice<sa::ControllerChoice>("switching");
        QVERIFY(kind && sw);
        QCOMPARE(kind->options.size(), sa::controllers().size());
        QVERIFY(kind->set(c, "tsmc"));
        QVERIFY(c.kind == sa::ControllerKind::Tsmc);
        QVERIFY(kind->get(c) == "tsmc");
        QVERIFY(!kind->set(c, "pid"));
        QVERIFY(c.kind == sa::ControllerKind::Tsmc);
        QVERIFY(sw->set(c, "tanh"));
        QVERIFY(c.switching == sa::SwitchingKind::Tanh);
        QVERIFY(sw->set(c, "fuzzy"));
        QVERIFY(c.switching == sa::SwitchingKind::Fuzzy);
        QVERIFY(!sw->set(c, "relay"));
        QVERIFY(c.switching == sa::SwitchingKind::Fuzzy);
    }
    void tablesAndDefaults() {
        checkTable<sa::ControllerChoice>("controller");
        checkTable<sa::ReachingParams>("reaching");
        checkTable<sa::NftsmcParams>("nftsmc");
        checkTable<sa::LinearSurfaceParams>("linear");
        checkTable<sa::TsmcParams>("tsmc");
        checkTable<sa::NtsmcParams>("ntsmc");
        checkTable<sa::CtcParams>("ctc");
    }
    void betaOutsideOneTwo() {
        sa::NftsmcParams p;
        p.beta = 2.3;
        p.alpha = 3.0;
        try {
            sa::validate(p, "nftsmc");
            QFAIL("beta = 2.3 accepted");
        } catch (const sa::ValidationError& e) {
            QCOMPARE(QString::fromStdString(e.field()), QString("nftsmc.beta"));
            QCOMPARE(QString(e.what()), QString("nftsmc.beta = 2.3: must lie in (1, 2)"));
        }
        p.beta = 1.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "nftsmc"), "nftsmc.beta");
    }
    void alphaNotAboveBeta() {
        sa::NftsmcParams p;
        p.alpha = 1.2;
        p.beta = 1.5;
        try {
            sa::validate(p, "nftsmc");
            QFAIL("alpha < beta accepted");
        } catch (const sa::ValidationError& e) {
            QCOMPARE(QString::fromStdString(e.field()), QString("nftsmc.alpha"));
            QCOMPARE(QString(e.what()),
                     QString("nftsmc.alpha = 1.2: must be greater than beta = 1.5"));
        }
        p.alpha = 1.5;  // equal is refused too: the surface needs α > β
        SA_EXPECT_FIELD_ERROR(sa::validate(p, "nftsmc"), "nftsmc.alpha");
    }
    void negativeGainsRefused() {
        sa::ReachingParams r;
        r.k01 = -1.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(r, "reaching"), "reaching.k01");
        r = {};
        r.k02 = 0.0;  // finite-time reaching needs k02 > 0
        SA_EXPECT_FIELD_ERROR(sa::validate(r, "reaching"), "reaching.k02");
        r = {};
        r.a2 = -0.1;
        SA_EXPECT_FIELD_ERROR(sa::validate(r, "reaching"), "reaching.a2");
        sa::NftsmcParams n;
        n.k2 = -0.5;
        SA_EXPECT_FIELD_ERROR(sa::validate(n, "nftsmc"), "nftsmc.k2");
        sa::LinearSurfaceParams l;
        l.lambda = 0.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(l, "linear"), "linear.lambda");
        sa::CtcParams c;
        c.kd = -3.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(c, "ctc"), "ctc.kd");
    }
    void exponentRanges() {
        sa::TsmcParams t;
        t.gamma = 1.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(t, "tsmc"), "tsmc.gamma");
        t = {};
        t.maxSingular = 0.5;
        SA_EXPECT_FIELD_ERROR(sa::validate(t, "tsmc"), "tsmc.maxSingular");
        sa::NtsmcParams n;
        n.pq = 2.0;
        SA_EXPECT_FIELD_ERROR(sa::validate(n, "ntsmc"), "ntsmc.pq");
    }
    // The window shows, and a run's name says, only what has an effect on the law: the
    // switching function where a reaching law reads it (fsmc has its own fuzzy one), φ where
    // the switching function has a layer (not sign) or for fsmc's fuzzy switching.
    void switchingAndLayerUsedWhereTheyAct() {
        using K = sa::ControllerKind;
        using W = sa::SwitchingKind;
        const auto uses = [](K k, W w, const char* name) {
            sa::ControllerChoice c;
            c.kind = k;
            c.switching = w;
            return c.uses(name);
        };
        for (K k : {K::NftsmcT2, K::Nftsmc, K::Tsmc, K::Ntsmc, K::Smc}) {
            for (W w : {W::Sign, W::Saturation, W::Tanh, W::Fuzzy}) {
                QVERIFY(uses(k, w, "switching"));
                QCOMPARE(uses(k, w, "boundaryLayer"), w != W::Sign);
            }
        }
        for (W w : {W::Sign, W::Saturation}) {
            QVERIFY(!uses(K::Fsmc, w, "switching"));
            QVERIFY(uses(K::Fsmc, w, "boundaryLayer"));
            for (K k : {K::Ctc, K::Sta})
                QVERIFY(!uses(k, w, "switching") && !uses(k, w, "boundaryLayer"));
        }
        QVERIFY(uses(K::Smc, W::Sign, "kind"));
    }

    void boundaryLayerMustBePositive() {
        sa::ControllerChoice c;
        c.boundaryLayer = 0.0;
        try {
            sa::validate(c, "controller");
            QFAIL("boundaryLayer = 0 accepted");
        } catch (const sa::ValidationError& e) {
            QCOMPARE(QString::fromStdString(e.field()), QString("controller.boundaryLayer"));
            QCOMPARE(QString(e.what()),
                     QString("controller.boundaryLayer = 0: must lie in (0, 2]"));
        }
    }
};

QTEST_APPLESS_MAIN(TestControlParams)
#include "test_control_params.moc"
