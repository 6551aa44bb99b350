// The control panel against the registry and the section list, offscreen: each law shows
// the sections it reads, every editor writes the field it names, the law and its gains
// come first, a refusal shows under its field, sliders put a default inside their span,
// labels are words, fields that do nothing hide, defaults come back per section and for
// all, and the fuzzy dock follows the law.
#include <QAbstractSpinBox>
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLayout>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QStyle>
#include <QStyleOptionGroupBox>
#include <QTest>
#include <QTextDocument>
#include <QToolButton>
#include <QWheelEvent>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>

#include "WindowTest.h"
#include "control/ControllerRegistry.h"
#include "settings/ControlPanel.h"
#include "settings/ParamRow.h"
#include "sim/Scenario.h"
#include "window/MainWindow.h"

using namespace sa;

namespace {

QString str(std::string_view s) {
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

// Lays the panel out without showing it, tall enough for every section.
void layOut(ui::ControlPanel& panel) {
    panel.resize(420, 6000);
    for (int pass = 0; pass < 3; ++pass) {
        QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
        for (QLayout* l : panel.findChildren<QLayout*>()) l->activate();
        panel.layout()->activate();
    }
}

int top(const ui::ControlPanel& panel, const QWidget* w) {
    return w->mapTo(&panel, QPoint(0, 0)).y();
}

// Opens the section's box if it can be folded and is.
void unfold(ui::ControlPanel& panel, const QString& section) {
    auto* fold = panel.findChild<QToolButton*>(section + "/fold");
    auto* box = panel.findChild<QGroupBox*>(section);
    // A field of the box, out of sight while the box is folded.
    auto* field = box ? box->findChild<QAbstractSpinBox*>() : nullptr;
    if (fold && field && !field->isVisibleTo(box)) fold->click();
}

// The label beside editor w in its section's form, or nullptr.
QLabel* labelOf(QWidget* w) {
    for (QFormLayout* form : w->window()->findChildren<QFormLayout*>()) {
        for (int i = 0; i < form->rowCount(); ++i) {
            QLayoutItem* field = form->itemAt(i, QFormLayout::FieldRole);
            QLayoutItem* label = form->itemAt(i, QFormLayout::LabelRole);
            if (!field || !label) continue;
            bool holds =
                field->widget() && (field->widget() == w || field->widget()->isAncestorOf(w));
            if (!holds && field->layout())
                for (int k = 0; k < field->layout()->count(); ++k)
                    if (field->layout()->itemAt(k)->widget() == w) holds = true;
            if (holds) return qobject_cast<QLabel*>(label->widget());
        }
    }
    return nullptr;
}

// Every numeric field as (section, field info, default value), for a loop over tables.
template <class Fn>
void forEachNumber(Fn&& fn) {
    const Scenario defaults;
    visitSections([&](auto section) {
        using T = std::remove_cvref_t<decltype(section.in(defaults))>;
        for (const Field<T>& f : T::fields())
            fn(section.name, f.info, f.get(section.in(defaults)), f.isFlag());
    });
}

}  // namespace

class TestControlPanel : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { test::useTestPaths(); }
    void init() { QTest::failOnWarning(QRegularExpression(".*")); }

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
                else if (isGainSection(controlSectionOf(section)))
                    shown = law.reads(controlSectionOf(section));
                QVERIFY2(box->isVisibleTo(&panel) == shown,
                         qPrintable(QString::fromUtf8(law.name.data()) + " / " + name));
            });
        }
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

    // 1. The law and the gains it reads, then disturbance and uncertainty, then the rest,
    // folded.
    void theLawAndItsGainsComeFirst() {
        ui::ControlPanel panel;
        for (const ControllerEntry& law : controllers()) {
            Scenario s;
            s.control.controller.kind = law.kind;
            panel.setScenario(s);
            layOut(panel);
            auto y = [&](std::string_view name) {
                auto* box = panel.findChild<QGroupBox*>(str(name));
                return box ? top(panel, box) : -1;
            };
            int last = y("controller");
            visitSections([&](auto section) {
                if (!isGainSection(controlSectionOf(section)) ||
                    !law.reads(controlSectionOf(section)))
                    return;
                QVERIFY2(y(section.name) > last,
                         qPrintable(str(law.name) + " / " + str(section.name)));
                last = y(section.name);
            });
            QVERIFY2(y("disturbance") > last, qPrintable(str(law.name)));
            QVERIFY(y("uncertainty") > y("disturbance"));
            visitSections([&](auto section) {
                const QString name = str(section.name);
                if (!controlSectionOf(section).empty() || section.name == "disturbance" ||
                    section.name == "uncertainty")
                    return;
                auto* box = panel.findChild<QGroupBox*>(name);
                QVERIFY(box);
                if (!box->isVisibleTo(&panel)) return;  // the fuzzy model of a law without it
                QVERIFY2(y(section.name) > y("uncertainty"), qPrintable(name));
            });
        }
        // The rest starts folded: its fields are out of sight until the box is opened; the
        // gains are in sight.
        ui::ControlPanel fresh;
        QVERIFY(fresh.findChild<QWidget*>("reaching.k01")->isVisibleTo(&fresh));
        QVERIFY(fresh.findChild<QWidget*>("disturbance.amplitude")->isVisibleTo(&fresh));
        for (const char* folded : {"loop.duration", "plant.substeps", "initial.q1", "arm.m1",
                                   "reference.amplitude1", "fuzzy.footprint"})
            QVERIFY2(!fresh.findChild<QWidget*>(folded)->isVisibleTo(&fresh), folded);
        unfold(fresh, "loop");
        QVERIFY(fresh.findChild<QWidget*>("loop.duration")->isVisibleTo(&fresh));
        auto* fold = fresh.findChild<QToolButton*>("loop/fold");
        fold->click();  // and folds again
        QVERIFY(!fresh.findChild<QWidget*>("loop.duration")->isVisibleTo(&fresh));
        // A click on a title folds its box too; a box keeps its state through a change of
        // law, a loaded scenario and a reset to defaults.
        auto* disturbance = fresh.findChild<QGroupBox*>("disturbance");
        layOut(fresh);
        QStyleOptionGroupBox opt;
        opt.initFrom(disturbance);
        opt.text = disturbance->title();
        opt.subControls = QStyle::SC_GroupBoxLabel;
        const QRect title = disturbance->style()->subControlRect(
            QStyle::CC_GroupBox, &opt, QStyle::SC_GroupBoxLabel, disturbance);
        QTest::mouseClick(disturbance, Qt::LeftButton, {}, title.center());
        auto* amplitude = fresh.findChild<QWidget*>("disturbance.amplitude");
        QVERIFY(!amplitude->isVisibleTo(&fresh));
        fresh.findChild<QComboBox*>("controller.kind")->setCurrentIndex(int(ControllerKind::Smc));
        Scenario s;
        s.control.controller.kind = ControllerKind::Tsmc;
        fresh.setScenario(s);
        fresh.findChild<QPushButton*>("allDefaults")->click();
        QVERIFY(!amplitude->isVisibleTo(&fresh));
        QVERIFY(!fresh.findChild<QWidget*>("loop.duration")->isVisibleTo(&fresh));
        QTest::mouseClick(disturbance, Qt::LeftButton, {}, title.center());
        QVERIFY(amplitude->isVisibleTo(&fresh));
    }

    // 2. The refusal and the reset note sit under the field, and stay until its next
    // accepted edit.
    void aWholeNumberTakesNoFraction() {
        // The row's editor rounds to its decimals, so the rule is reached through the row's
        // signal: a fraction for an int member would be stored cut (1.5 as 1) and pass.
        ui::ControlPanel panel;
        ui::ParamRow* substeps = nullptr;
        for (auto* row : panel.findChildren<ui::ParamRow*>())
            if (row->findChild<QDoubleSpinBox*>("plant.substeps")) substeps = row;
        QVERIFY(substeps);
        const Scenario before = panel.scenario();
        emit substeps->edited(1.5);
        QVERIFY2(panel.refusal().contains("plant.substeps = 1.5: must be a whole number"),
                 qPrintable(panel.refusal()));
        QCOMPARE(panel.scenario().plant.substeps, before.plant.substeps);
        emit substeps->edited(3);
        QVERIFY2(panel.refusal().isEmpty(), qPrintable(panel.refusal()));
        QCOMPARE(panel.scenario().plant.substeps, 3);
    }
    void aRefusalShowsUnderItsField() {
        ui::ControlPanel panel;
        layOut(panel);
        auto* alpha = panel.findChild<QDoubleSpinBox*>("nftsmc.alpha");
        auto* beta = panel.findChild<QDoubleSpinBox*>("nftsmc.beta");
        auto* box = panel.findChild<QGroupBox*>("nftsmc");
        QVERIFY(alpha && beta && box);
        const double was = alpha->value();
        alpha->setValue(panel.scenario().control.nftsmc.beta - 0.2);  // α ≤ β
        QVERIFY2(panel.refusal().contains("nftsmc.alpha"), qPrintable(panel.refusal()));
        QCOMPARE(alpha->value(), was);
        layOut(panel);
        auto shownUnderAlpha = [&] {
            for (QLabel* l : panel.findChildren<QLabel*>()) {
                if (!l->isVisibleTo(&panel) || !l->text().contains("nftsmc.alpha")) continue;
                if (box->isAncestorOf(l) && top(panel, l) > top(panel, alpha) &&
                    top(panel, l) < top(panel, beta))
                    return true;
            }
            return false;
        };
        QVERIFY(shownUnderAlpha());
        // Another field's accepted edit leaves it; alpha's own accepted edit clears it.
        auto* k1 = panel.findChild<QDoubleSpinBox*>("nftsmc.k1");
        k1->setValue(k1->value() + k1->singleStep());
        QVERIFY(panel.refusal().isEmpty());
        QVERIFY(shownUnderAlpha());
        alpha->setValue(was + 0.5);
        QVERIFY(panel.refusal().isEmpty());
        QVERIFY(!shownUnderAlpha());

        // "Applies at the next reset" likewise, under the control rate, until the reset.
        unfold(panel, "loop");
        auto* rate = panel.findChild<QDoubleSpinBox*>("loop.rate");
        auto* loop = panel.findChild<QGroupBox*>("loop");
        QVERIFY(rate && loop);
        rate->setValue(500.0);
        QCOMPARE(panel.scenario().loop.rate, 500.0);
        layOut(panel);
        // The note belongs to the rate's own row (the folded box was never laid out).
        auto noteUnderRate = [&] {
            for (QLabel* l : panel.findChildren<QLabel*>())
                if (l->isVisibleTo(&panel) && l->text().contains("reset") &&
                    loop->isAncestorOf(l) && rate->parentWidget() != loop &&
                    rate->parentWidget()->isAncestorOf(l) && l->y() >= rate->y())
                    return true;
            return false;
        };
        QVERIFY(noteUnderRate());
        panel.resetApplied();
        QVERIFY(!noteUnderRate());
    }

    // 3. Sliders of fields that span decades put the default well inside, not at an end.
    void aDefaultSitsInsideItsSlider() {
        ui::ControlPanel panel;
        forEachNumber([&](std::string_view section, const ParamInfo& in, double def, bool flag) {
            if (flag) return;
            const QString key = str(qualified(section, in.name));
            auto* slider = panel.findChild<QSlider*>(key + "/slider");
            QVERIFY2(slider, qPrintable(key));
            const double u = double(slider->value() - slider->minimum()) /
                             (slider->maximum() - slider->minimum());
            if (def > in.range.min && def < in.range.max)
                QVERIFY2(u > 0.0 && u < 1.0, qPrintable(key + " at " + QString::number(u)));
        });
        for (const char* key :
             {"disturbance.amplitude", "loop.duration", "controller.boundaryLayer"}) {
            auto* slider = panel.findChild<QSlider*>(QString(key) + "/slider");
            const double u = double(slider->value()) / slider->maximum();
            QVERIFY2(u > 0.1 && u < 0.9, qPrintable(QString(key) + " at " + QString::number(u)));
        }
        // Dragging the amplitude's handle to the middle gives a value of the default's order,
        // not half the range.
        auto* amp = panel.findChild<QSlider*>("disturbance.amplitude/slider");
        amp->setValue(amp->maximum() / 2);
        const double a = panel.scenario().disturbance.amplitude;
        QVERIFY2(a > 1.0 && a < 100.0, qPrintable(QString::number(a)));
    }

    // The wheel on its way down the panel turns no field it passes over.
    void theWheelScrollsPastUnfocusedFields() {
        ui::ControlPanel panel;
        const Scenario before = panel.scenario();
        for (const char* key :
             {"disturbance.amplitude/slider", "disturbance.frequency", "controller.switching"}) {
            auto* w = panel.findChild<QWidget*>(key);
            QVERIFY2(w, key);
            QVERIFY(!w->hasFocus());
            for (int delta : {-120, 120, -120}) {
                QWheelEvent wheel(QPointF(5, 5), w->mapToGlobal(QPointF(5, 5)), QPoint(),
                                  QPoint(0, delta), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase,
                                  false);
                QCoreApplication::sendEvent(w, &wheel);
            }
            QVERIFY2(panel.scenario() == before, key);
        }
    }

    // 4. Labels are the paper's symbol and words; decimals fit the default; fields that do
    // nothing are hidden.
    void labelsAreWords() {
        ui::ControlPanel panel;
        const QRegularExpression identifier("\\b[a-z]+[A-Z0-9][A-Za-z0-9]*\\b");
        const QRegularExpression word("[A-Za-z]{3,}");
        forEachNumber([&](std::string_view section, const ParamInfo& in, double def, bool flag) {
            const QString key = str(qualified(section, in.name));
            QWidget* editor = flag ? static_cast<QWidget*>(panel.findChild<QCheckBox*>(key))
                                   : panel.findChild<QDoubleSpinBox*>(key);
            QVERIFY2(editor, qPrintable(key));
            QLabel* label = labelOf(editor);
            QVERIFY2(label, qPrintable(key));
            QTextDocument doc;
            doc.setHtml(label->text());
            const QString text =
                label->textFormat() == Qt::RichText ||
                        (label->textFormat() == Qt::AutoText && Qt::mightBeRichText(label->text()))
                    ? doc.toPlainText()
                    : label->text();  // what the label shows
            QVERIFY2(!identifier.match(text).hasMatch(), qPrintable(key + ": " + text));
            QVERIFY2(!text.contains(QRegularExpression("&[a-z]+;")), qPrintable(key + ": " + text));
            QVERIFY2(word.match(text).hasMatch(), qPrintable(key + ": " + text));
            if (!in.symbol.empty())  // k_p is printed k with a subscript p
                QVERIFY2(text.contains(str(in.symbol).remove('_')), qPrintable(key + ": " + text));
            if (flag || def == 0.0) return;
            // Three significant digits of the default, no more decimals than that.
            auto* spin = static_cast<QDoubleSpinBox*>(editor);
            const int most = std::max(0, 2 - int(std::floor(std::log10(std::abs(def)))));
            QVERIFY2(in.integer ? spin->decimals() == 0 : spin->decimals() <= most,
                     qPrintable(key + ": " + QString::number(spin->decimals())));
            QVERIFY2(std::abs(spin->value() - def) <= 0.005 * std::abs(def), qPrintable(key));
        });
        // The lists' options are words too: the law by its title with its code beside.
        auto* kind = panel.findChild<QComboBox*>("controller.kind");
        QVERIFY(kind);
        QCOMPARE(std::size_t(kind->count()), controllers().size());
        for (int i = 0; i < kind->count(); ++i) {
            const ControllerEntry& law = controllers()[std::size_t(i)];
            QCOMPARE(kind->itemText(i), str(law.title) + " (" + str(law.name) + ")");
        }
        kind->setCurrentIndex(int(ControllerKind::Ctc));
        QVERIFY(panel.scenario().control.controller.kind == ControllerKind::Ctc);
        auto* switching = panel.findChild<QComboBox*>("controller.switching");
        QVERIFY(switching);
        QVERIFY(switching->itemText(switching->findText("sat", Qt::MatchContains))
                    .contains("Saturation"));
    }
    void fieldsThatDoNothingHide() {
        ui::ControlPanel panel;
        unfold(panel, "reference");
        unfold(panel, "plant");
        auto shown = [&](const char* key) {
            auto* w = panel.findChild<QWidget*>(key);
            return w && w->isVisibleTo(&panel);
        };
        auto choose = [&](const char* key, const char* option) {
            auto* c = panel.findChild<QComboBox*>(key);
            QVERIFY(c);
            c->setCurrentIndex(c->findText(option, Qt::MatchContains));
        };
        QVERIFY(panel.scenario().reference.kind == ReferenceKind::PaperSine);
        QVERIFY(shown("reference.amplitude1") && shown("reference.frequency"));
        QVERIFY(!shown("reference.step1") && !shown("reference.step2"));
        QVERIFY(!shown("reference.riseTime"));
        choose("reference.kind", "(step)");
        QVERIFY(panel.scenario().reference.kind == ReferenceKind::Step);
        QVERIFY(shown("reference.step1") && shown("reference.riseTime"));
        QVERIFY(!shown("reference.amplitude1") && !shown("reference.frequency"));
        choose("reference.kind", "(square)");
        QVERIFY(shown("reference.amplitude1") && shown("reference.riseTime"));
        QVERIFY(!shown("reference.step2"));
        // RK4 of Bullet only for the Bullet plant; the switching function not for ctc.
        QVERIFY(shown("plant.bulletRK4"));
        choose("plant.kind", "(analytic)");
        QVERIFY(!shown("plant.bulletRK4"));
        QVERIFY(shown("controller.switching") && shown("controller.boundaryLayer"));
        choose("controller.kind", "(ctc)");
        QVERIFY(!shown("controller.switching") && !shown("controller.boundaryLayer"));
    }

    // 5. Defaults per section and for all, each as one validated change.
    void defaultsComeBackAsOneChange() {
        ui::ControlPanel panel;
        Scenario s;
        s.disturbance.amplitude = 7.0;
        s.disturbance.frequency = 3.0;
        s.loop.rate = 200.0;
        s.control.nftsmc.k1 = 4.0;
        panel.setScenario(s);
        QSignalSpy changes(&panel, &ui::ControlPanel::scenarioChanged);
        auto* section = panel.findChild<QToolButton*>("disturbance/defaults");
        QVERIFY(section);
        section->click();
        QCOMPARE(changes.count(), 1);
        QVERIFY(panel.scenario().disturbance == DisturbanceParams{});
        QCOMPARE(panel.scenario().loop.rate, 200.0);  // other sections keep their values
        QCOMPARE(panel.scenario().control.nftsmc.k1, 4.0);
        auto* all = panel.findChild<QPushButton*>("allDefaults");
        QVERIFY(all);
        all->click();
        QCOMPARE(changes.count(), 2);
        QVERIFY(panel.scenario() == Scenario{});
        QVERIFY(panel.refusal().isEmpty());
        // The rate waits for a reset: its note says so.
        bool note = false;
        for (QLabel* l : panel.findChild<QGroupBox*>("loop")->findChildren<QLabel*>())
            if (!l->isHidden() && l->text().contains("reset")) note = true;
        QVERIFY(note);
    }

    // 6. The fuzzy dock shows only for a law that runs on the fuzzy model.
    void theFuzzyDockFollowsTheLaw() {
        ui::MainWindow w(false);
        auto* dock = w.findChild<QDockWidget*>("fuzzyDock");
        auto* kind = w.controls().findChild<QComboBox*>("controller.kind");
        QVERIFY(dock && kind);
        for (const ControllerEntry& law : controllers()) {
            kind->setCurrentIndex(int(law.kind));
            QVERIFY(w.controls().scenario().control.controller.kind == law.kind);
            QVERIFY2(dock->isHidden() == !law.fuzzyModel, law.name.data());
        }
        Scenario s;
        s.control.controller.kind = ControllerKind::Ctc;
        w.useScenario(s);
        QVERIFY(dock->isHidden());
    }
};

QTEST_MAIN(TestControlPanel)
#include "test_control_panel.moc"
