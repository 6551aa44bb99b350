// The fuzzy model's view: at small and large sizes, in the window's text and in
// presentation mode's larger one, every text lies whole inside the view and clear of the
// others; its plots name their axes and rules, and the model's error its units.
#include <QApplication>
#include <QFontMetricsF>
#include <QTest>

#include "views/FuzzyView.h"

using namespace sa;

namespace {

QString rect(const QRectF& r) {
    return QString("%1,%2 %3×%4").arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height());
}

}  // namespace

class TestFuzzyView : public QObject {
    Q_OBJECT
  private slots:
    void everyTextIsWholeAndApart_data() {
        QTest::addColumn<QSize>("size");
        QTest::addColumn<int>("pixels");
        QTest::newRow("least") << QSize(260, 240) << 12;
        QTest::newRow("hint") << QSize(420, 360) << 12;
        QTest::newRow("presentation") << QSize(420, 500) << 24;
        QTest::newRow("presentation, tall") << QSize(560, 900) << 28;
    }
    void everyTextIsWholeAndApart() {
        QFETCH(QSize, size);
        QFETCH(int, pixels);
        ui::FuzzyView v;
        QFont f = v.font();
        f.setPixelSize(pixels);
        v.setFont(f);
        v.resize(size);
        v.setInputs(0.4, -1.1);
        const QFontMetricsF fm(f);
        const std::vector<ui::FuzzyView::Label> labels = v.labels();
        QVERIFY(labels.size() > 8);
        for (std::size_t i = 0; i < labels.size(); ++i) {
            const ui::FuzzyView::Label& l = labels[i];
            QVERIFY2(QRectF(v.rect()).contains(l.rect), qPrintable(l.text + " at " + rect(l.rect)));
            const QRectF need = fm.boundingRect(l.rect, l.flags, l.text);
            QVERIFY2(need.width() <= l.rect.width() + 0.5 && need.height() <= l.rect.height() + 0.5,
                     qPrintable(l.text + " needs " + rect(need) + " in " + rect(l.rect)));
            for (std::size_t j = 0; j < i; ++j)
                QVERIFY2(!l.rect.intersects(labels[j].rect),
                         qPrintable(l.text + " over " + labels[j].text));
        }
    }

    void theAxesRulesAndUnitsAreNamed() {
        ui::FuzzyView v;
        v.resize(420, 360);
        QStringList texts;
        for (const ui::FuzzyView::Label& l : v.labels()) texts << l.text;
        const QString all = texts.join('\n');
        for (const char* word : {"q₁ [rad]", "q₂ [rad]", "μ 1", "f 1", "A₁B₁", "A₃B₃",
                                 "|M̂−M₀| = ", "kg·m²", "N·m", "−1.57", "1.57"})
            QVERIFY2(all.contains(QString::fromUtf8(word)), qPrintable(word + ("\n" + all)));
    }
};

QTEST_MAIN(TestFuzzyView)
#include "test_fuzzy_view.moc"
