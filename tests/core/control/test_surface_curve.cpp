// The sliding surfaces S = 0 the phase plane draws, against their closed-form
// inverses: ė = −λe (linear), ė = −b|e|^γ sign e (TSMC), and for eq. (9)
// ė = −sign(A)(|A|/k₂)^(1/β) with A = e + k₁|e|^α sign e.
#include <QTest>

#include <cmath>

#include "control/ControlParams.h"
#include "control/SurfaceCurve.h"

using namespace sa;

namespace {

double sgn(double v) {
    return v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0;
}

void compareCurve(ControllerKind k, const ControlParams& p,
                  double (*exact)(const ControlParams&, double)) {
    const auto curve = surfaceCurve(controllerEntry(k), p, -0.4, 0.4, 41, 1e3);
    QCOMPARE(curve.size(), std::size_t(41));
    for (const auto& [e, de] : curve) {
        const double want = exact(p, e);
        QVERIFY2(std::abs(de - want) <= 1e-9 * std::max(1.0, std::abs(want)),
                 qPrintable(QString("%1 at e = %2: %3 vs %4")
                                .arg(QString::fromUtf8(controllerEntry(k).name.data()))
                                .arg(e)
                                .arg(de)
                                .arg(want)));
    }
}

}  // namespace

class TestSurfaceCurve : public QObject {
    Q_OBJECT
  private slots:
    void linearIsTheLine() {
        ControlParams p;
        p.linear.lambda = 3.5;
        for (ControllerKind k : {ControllerKind::Smc, ControllerKind::Fsmc, ControllerKind::Sta})
            compareCurve(k, p,
                         [](const ControlParams& q, double e) { return -q.linear.lambda * e; });
    }
    void terminalSurfaces() {
        ControlParams p;
        compareCurve(ControllerKind::Tsmc, p, [](const ControlParams& q, double e) {
            return -q.tsmc.b * std::pow(std::abs(e), q.tsmc.gamma) * sgn(e);
        });
        compareCurve(ControllerKind::Ntsmc, p, [](const ControlParams& q, double e) {
            // e + |ė|^(p/q) sign(ė) / b = 0
            return -sgn(e) * std::pow(std::abs(e) * q.ntsmc.b, 1.0 / q.ntsmc.pq);
        });
    }
    void theNftsmcSurfaceOfEq9() {
        ControlParams p;
        for (ControllerKind k : {ControllerKind::Nftsmc, ControllerKind::NftsmcT2})
            compareCurve(k, p, [](const ControlParams& q, double e) {
                const auto& n = q.nftsmc;
                const double a = e + n.k1 * std::pow(std::abs(e), n.alpha) * sgn(e);
                return -sgn(a) * std::pow(std::abs(a) / n.k2, 1.0 / n.beta);
            });
    }
    void noSurfaceNoCurve() {
        QVERIFY(surfaceCurve(controllerEntry(ControllerKind::Ctc), ControlParams{}, -1, 1, 10, 1e3)
                    .empty());
        // A surface beyond the limit is left out rather than drawn at the edge.
        ControlParams p;
        p.linear.lambda = 100.0;
        QCOMPARE(surfaceCurve(controllerEntry(ControllerKind::Smc), p, -1, 1, 21, 50).size(),
                 std::size_t(1 + 2 * 5));  // |e| ≤ 0.5 only
    }
};

QTEST_APPLESS_MAIN(TestSurfaceCurve)
#include "test_surface_curve.moc"
