#include "ControlPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <type_traits>

namespace sa::ui {

namespace {

QString str(std::string_view s) {
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

// A law's gain sections show while it runs and hide for the other laws; the fuzzy
// model's section shows while a law runs on that model; every other section always shows.
bool relevant(const ControllerEntry& law, std::string_view section, bool fuzzyModelSection) {
    if (fuzzyModelSection) return law.fuzzyModel;
    return !isGainSection(section) || law.reads(section);
}

}  // namespace

ControlPanel::ControlPanel(QWidget* parent) : QWidget(parent) {
    layout_ = new QVBoxLayout(this);
    message_ = new QLabel(this);
    message_->setObjectName("refusal");
    message_->setWordWrap(true);
    message_->setStyleSheet("color: #b00020; font-weight: bold;");
    message_->hide();
    resetNote_ = new QLabel(tr("⟲ Some changes apply at the next reset."), this);
    resetNote_->setObjectName("resetNote");
    resetNote_->setStyleSheet("color: #8a6d00;");
    resetNote_->hide();
    layout_->addWidget(message_);
    layout_->addWidget(resetNote_);
    visitSections([this](auto section) { addSection(section); });
    layout_->addStretch(1);
    showSectionsOf(scenario_.control.controller.kind);
    refresh();
}

// S is a Section of the scenario (sim/Scenario.h): every row reaches its field through
// S::in, fixed here once.
template <class S>
void ControlPanel::addSection(S section) {
    using T = std::remove_cvref_t<decltype(S::in(scenario_))>;
    auto* box = new QGroupBox(str(section.title), this);
    box->setObjectName(str(section.name));
    auto* form = new QFormLayout(box);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    for (const ChoiceField<T>& c : T::choices()) {
        auto row = std::make_unique<ChoiceRow>();
        row->key = qualified(section.name, c.name);
        row->needsReset = c.needsReset;
        row->get = [&c](const Scenario& s) { return c.get(S::in(s)); };
        row->set = [&c](Scenario& s, std::string_view v) { return c.set(S::in(s), v); };
        row->combo = new QComboBox(box);
        row->combo->setObjectName(QString::fromStdString(row->key));
        for (std::string_view o : c.options) row->combo->addItem(str(o));
        // The laws' options are the registry's names: each tells its title on hover.
        if (c.options.data() == controllerNames().data())
            for (int i = 0; i < row->combo->count(); ++i)
                row->combo->setItemData(i, str(controllers()[std::size_t(i)].title),
                                        Qt::ToolTipRole);
        row->combo->setToolTip(str(c.doc) +
                               (c.needsReset ? tr("\nApplies at the next reset.") : ""));
        ChoiceRow* r = row.get();
        connect(r->combo, &QComboBox::currentTextChanged, this,
                [this, r](const QString& o) { chosen(*r, o); });
        form->addRow(str(c.name) + (c.needsReset ? " ⟲" : ""), r->combo);
        choices_.push_back(std::move(row));
    }
    for (const Field<T>& f : T::fields()) {
        auto row = std::make_unique<NumberRow>();
        row->key = qualified(section.name, f.info.name);
        row->info = f.info;
        row->get = [&f](const Scenario& s) { return f.get(S::in(s)); };
        row->set = [&f](Scenario& s, double v) { f.set(S::in(s), v); };
        if (f.isFlag()) {
            row->check = new QCheckBox(box);
            row->check->setObjectName(QString::fromStdString(row->key));
        }
        buildNumber(*row, form);
        numbers_.push_back(std::move(row));
    }
    layout_->addWidget(box);
    sections_.push_back({section.name, std::is_same_v<T, FuzzyModelParams>, box});
}

void ControlPanel::buildNumber(NumberRow& row, QFormLayout* form) {
    const ParamInfo& in = row.info;
    QString label = str(in.symbol.empty() ? in.name : in.symbol);
    if (!in.symbol.empty() && in.symbol != in.name) label += " (" + str(in.name) + ")";
    if (in.needsReset) label += " ⟲";
    const QString tip = QString("<b>%1</b> %2<br>%3<br>range %4%5")
                            .arg(str(in.symbol), in.unit.empty() ? "" : "[" + str(in.unit) + "]",
                                 str(in.doc), str(in.range.describe()),
                                 in.needsReset ? tr("<br>Applies at the next reset.") : "");
    const QString key = QString::fromStdString(row.key);
    NumberRow* r = &row;
    if (row.check) {
        row.check->setToolTip(tip);
        connect(row.check, &QCheckBox::toggled, this,
                [this, r](bool on) { edited(*r, on ? 1 : 0); });
        form->addRow(label, row.check);
        return;
    }
    // The slider spans the range, or a practical part of an unbounded one
    // around the default value; the spin box accepts the whole range.
    const double def = std::abs(row.get(Scenario{}));
    const Range& rg = in.range;
    row.lo = std::isfinite(rg.min) ? rg.min : -std::max(10.0, 10.0 * def);
    row.hi = std::isfinite(rg.max) ? rg.max : std::max(row.lo + 10.0, 10.0 * std::max(def, 1.0));
    row.spin = new QDoubleSpinBox;
    row.spin->setObjectName(key);
    row.spin->setDecimals(in.integer ? 0 : 4);
    row.spin->setRange(std::isfinite(rg.min) ? rg.min : -1e9, std::isfinite(rg.max) ? rg.max : 1e9);
    row.spin->setSingleStep(in.integer ? 1.0 : (row.hi - row.lo) / 100.0);
    row.spin->setKeyboardTracking(false);
    row.spin->setSuffix(in.unit.empty() ? "" : " " + str(in.unit));
    row.spin->setToolTip(tip);
    row.slider = new QSlider(Qt::Horizontal);
    row.slider->setObjectName(key + "/slider");
    row.slider->setRange(
        0, in.integer ? int(std::min(row.hi - row.lo, double(kSliderSteps))) : kSliderSteps);
    row.slider->setToolTip(tip);
    connect(row.spin, &QDoubleSpinBox::valueChanged, this, [this, r](double v) { edited(*r, v); });
    connect(row.slider, &QSlider::valueChanged, this, [r](int pos) {
        const double v = r->lo + (r->hi - r->lo) * pos / std::max(1, r->slider->maximum());
        r->spin->setValue(r->info.integer ? std::round(v) : v);
    });
    auto* line = new QHBoxLayout;
    line->addWidget(row.slider, 3);
    line->addWidget(row.spin, 2);
    form->addRow(label, line);
}

void ControlPanel::edited(NumberRow& row, double v) {
    Scenario candidate = scenario_;
    row.set(candidate, v);
    if (!accept(candidate, row.info.needsReset, row.key)) refresh();
}

void ControlPanel::chosen(ChoiceRow& row, const QString& option) {
    Scenario candidate = scenario_;
    if (!row.set(candidate, option.toStdString()) || !accept(candidate, row.needsReset, row.key))
        refresh();
}

// Validates the whole scenario, so cross-field rules (α > β) are checked too;
// a refused value is named in the panel and the previous one comes back.
bool ControlPanel::accept(const Scenario& candidate, bool needsReset, const std::string& key) {
    try {
        validate(candidate);
    } catch (const ValidationError& e) {
        message_->setText(tr("Refused: %1").arg(QString::fromUtf8(e.what())));
        message_->show();
        return false;
    }
    (void)key;
    message_->clear();
    message_->hide();
    const bool kindChanged = candidate.control.controller.kind != scenario_.control.controller.kind;
    scenario_ = candidate;
    if (needsReset) resetNote_->show();
    if (kindChanged) showSectionsOf(scenario_.control.controller.kind);
    refresh();
    emit scenarioChanged(scenario_);
    return true;
}

void ControlPanel::refresh() {
    for (auto& r : numbers_) {
        const double v = r->get(scenario_);
        if (r->check) {
            const QSignalBlocker b(r->check);
            r->check->setChecked(v != 0.0);
            continue;
        }
        const QSignalBlocker b1(r->spin), b2(r->slider);
        r->spin->setValue(v);
        const double u = std::clamp((v - r->lo) / (r->hi - r->lo), 0.0, 1.0);
        r->slider->setValue(int(std::lround(u * r->slider->maximum())));
    }
    for (auto& c : choices_) {
        const QSignalBlocker b(c->combo);
        c->combo->setCurrentText(str(c->get(scenario_)));
    }
}

void ControlPanel::showSectionsOf(ControllerKind k) {
    const ControllerEntry& law = controllerEntry(k);
    for (const SectionBox& s : sections_) {
        const bool gains = s.name == "controller" || (isGainSection(s.name) && !s.fuzzyModel);
        s.box->setVisible(relevant(law, s.name, s.fuzzyModel) && (gains || !gainsOnly_));
    }
}

void ControlPanel::setGainsOnly(bool on) {
    gainsOnly_ = on;
    showSectionsOf(scenario_.control.controller.kind);
}

void ControlPanel::setScenario(const Scenario& s) {
    scenario_ = s;
    showSectionsOf(s.control.controller.kind);
    refresh();
}

void ControlPanel::resetApplied() {
    resetNote_->hide();
}

QString ControlPanel::refusal() const {
    return message_->isHidden() ? QString() : message_->text();
}

}  // namespace sa::ui
