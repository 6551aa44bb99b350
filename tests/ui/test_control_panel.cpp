// The control panel against the registry and the section list, offscreen: each law shows
// the sections it reads, and every editor writes the field it names.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QTest>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>

#include "ControlPanel.h"
#include "control/ControllerRegistry.h"
#include "sim/Scenario.h"

using namespace sa;

class TestControlPanel : public QObject {
    Q_OBJECT
  private slots:
    void eachLawShowsTheSectionsItReads() {
        ui::ControlPanel panel;
        for (const ControllerEntry& law : controllers()) {
            Scenario s;
            s.control.controller.kind = law.kind;
            panel.setScenario(s);
            visitSections([&](auto section) {
                using T = std::remove_cvref_t<decltype(section.in(s))>;
                const QString name = QString::fromUtf8(section.name.data(), section.name.size());
                const auto* box = panel.findChild<QGroupBox*>(name);
                QVERIFY2(box, qPrintable(name));
                QCOMPARE(box->title(),
                         QString::fromUtf8(section.title.data(), section.title.size()));
                bool shown = true;
                if constexpr (std::is_same_v<T, FuzzyModelParams>)
                    shown = law.fuzzyModel;
                else if (isGainSection(section.name))
                    shown = law.reads(section.name);
                QVERIFY2(box->isVisibleTo(&panel) == shown,
                         qPrintable(QString::fromUtf8(law.name.data()) + " / " + name));
            });
        }
    }
    void theKindListTitlesEveryLaw() {
        ui::ControlPanel panel;
        auto* kind = panel.findChild<QComboBox*>("controller.kind");
        QVERIFY(kind);
        QCOMPARE(std::size_t(kind->count()), controllers().size());
        for (int i = 0; i < kind->count(); ++i) {
            const ControllerEntry& law = controllers()[std::size_t(i)];
            QCOMPARE(kind->itemText(i), QString::fromUtf8(law.name.data(), law.name.size()));
            QCOMPARE(kind->itemData(i, Qt::ToolTipRole).toString(),
                     QString::fromUtf8(law.title.data(), law.title.size()));
        }
        kind->setCurrentText("ctc");
        QVERIFY(panel.scenario().control.controller.kind == ControllerKind::Ctc);
    }
    void everyEditorWritesItsOwnField() {
        // A step up (or down at the top) of each number changes that field, in its section.
        ui::ControlPanel panel;
        visitSections([&](auto section) {
            using T = std::remove_cvref_t<decltype(section.in(std::declval<Scenario&>()))>;
            for (const Field<T>& f : T::fields()) {
                const std::string key = qualified(section.name, f.info.name);
                const Scenario before = panel.scenario();
                const double old = f.get(section.in(before));
                if (f.isFlag()) {
                    auto* check = panel.findChild<QCheckBox*>(QString::fromStdString(key));
                    QVERIFY2(check, key.c_str());
                    check->setChecked(!check->isChecked());
                } else {
                    auto* spin = panel.findChild<QDoubleSpinBox*>(QString::fromStdString(key));
                    QVERIFY2(spin, key.c_str());
                    const double up = spin->value() + spin->singleStep();
                    spin->setValue(up <= spin->maximum() ? up : spin->value() - spin->singleStep());
                }
                QVERIFY2(panel.refusal().isEmpty(), qPrintable(panel.refusal()));
                const double now = f.get(section.in(panel.scenario()));
                QVERIFY2(now != old, key.c_str());
                // Only that field moved: put it back and the scenario is the one before.
                Scenario restored = panel.scenario();
                f.set(section.in(restored), old);
                panel.setScenario(restored);
                bool same = true;
                visitSections([&](auto other) {
                    using U = std::remove_cvref_t<decltype(other.in(before))>;
                    for (const Field<U>& g : U::fields())
                        if (g.get(other.in(before)) != g.get(other.in(panel.scenario())))
                            same = false;
                });
                QVERIFY2(same, key.c_str());
            }
        });
    }
};

QTEST_MAIN(TestControlPanel)
#include "test_control_panel.moc"
