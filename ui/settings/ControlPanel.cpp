#include "settings/ControlPanel.h"

#include <QColor>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <climits>
#include <type_traits>

#include "settings/ChoiceRow.h"
#include "settings/FieldText.h"
#include "settings/ParamRow.h"
#include "settings/SectionBox.h"
#include "worker/SimulationWorker.h"

namespace sa::ui {

namespace {

QString str(std::string_view s) {
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

// The struct's own rule for fields that have no effect now (sa::ReferenceParams::uses).
template <class T>
bool appliesIn(const T& s, std::string_view name) {
    if constexpr (requires { s.uses(name); })
        return s.uses(name);
    else
        return true;
}

}  // namespace

ControlPanel::ControlPanel(SimulationWorker* worker, QWidget* parent)
    : QWidget(parent), worker_(worker) {
    auto* layout = new QVBoxLayout(this);
    edited_ = new QLabel(this);
    edited_->setObjectName("editedRun");
    edited_->setWordWrap(true);  // a long name wraps; it never widens the dock
    edited_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    edited_->setToolTip(tr("The run these settings are of: select another in the Runs panel"));
    edited_->hide();
    layout->addWidget(edited_);
    auto* top = new QHBoxLayout;
    auto* all = new QPushButton(tr("All settings to defaults"), this);
    all->setObjectName("allDefaults");
    all->setToolTip(tr("Put every setting of every section back to its default"));
    connect(all, &QPushButton::clicked, this, &ControlPanel::restoreAllDefaults);
    top->addStretch(1);
    top->addWidget(all);
    layout->addLayout(top);
    sectionsLayout_ = new QVBoxLayout;
    layout->addLayout(sectionsLayout_);
    layout->addStretch(1);
    visitSections([this](auto section) { addSection(section); });
    for (Section& s : sections_) s.box->setCollapsed(rank(s.name, s.control) > 3);
    arrange();
    fitSpinWidths();
    refresh();
}

// The spin boxes of a section share one width, so their sliders line up. On the desktop
// one with a long unit may shrink to 14 digits' width (the tooltip has the unit); the few
// gains of presentation mode show theirs whole, each row putting its editors under its
// label if need be (SectionBox). The widths follow the text's size.
void ControlPanel::fitSpinWidths() {
    const int cap = gainsOnly_ ? INT_MAX : fontMetrics().horizontalAdvance(QString(14, QChar('0')));
    for (const Section& s : sections_) {
        int spinWidth = 0;
        for (ParamRow* p : s.box->findChildren<ParamRow*>())
            if (p->spinWidthHint() <= cap) spinWidth = std::max(spinWidth, p->spinWidthHint());
        for (ParamRow* p : s.box->findChildren<ParamRow*>())
            p->setSpinWidth(p->spinWidthHint() <= cap ? spinWidth : cap);
    }
}

void ControlPanel::changeEvent(QEvent* e) {
    QWidget::changeEvent(e);
    // After the editors have taken the new font too (their hints follow it).
    if (e->type() == QEvent::FontChange)
        QMetaObject::invokeMethod(this, &ControlPanel::fitSpinWidths, Qt::QueuedConnection);
}

ControlPanel::~ControlPanel() = default;

// S is a Section of the scenario (sim/Scenario.h): every row reaches its field through
// S::in, fixed here once.
template <class S>
void ControlPanel::addSection(S section) {
    using T = std::remove_cvref_t<decltype(S::in(scenario_))>;
    static const Scenario defaults{};
    auto* box = new SectionBox(str(section.name), str(section.title), this);
    QFormLayout* form = box->form();
    const std::string_view sectionName = section.name;
    // A wide row (a list of long titles) puts its label above the editors.
    auto add = [&](std::unique_ptr<Row> row, const QString& label, const QString& tip,
                   bool wide = false) {
        auto* text = new QLabel(label, box);
        text->setTextFormat(Qt::RichText);
        text->setToolTip(tip);
        text->setBuddy(row->widget);
        row->widget->setToolTip(tip);
        row->label = text;
        row->section = sectionName;
        row->box = box;
        if (wide) {
            form->addRow(text);
            form->addRow(row->widget);
        } else {
            form->addRow(text, row->widget);
        }
        rows_.push_back(std::move(row));
    };
    for (const ChoiceField<T>& c : T::choices()) {
        auto row = std::make_unique<Row>();
        row->key = qualified(section.name, c.name);
        row->needsReset = c.needsReset;
        auto* w = new ChoiceRow(QString::fromStdString(row->key), c.options, c.optionTitles, box);
        row->widget = w;
        row->display = [&c, w](const Scenario& s) { w->display(c.get(S::in(s))); };
        row->differs = [&c](const Scenario& a, const Scenario& b) {
            return c.get(S::in(a)) != c.get(S::in(b));
        };
        row->applies = [&c](const Scenario& s) { return appliesIn(S::in(s), c.name); };
        Row* r = row.get();
        connect(w, &ChoiceRow::chosen, this, [this, r, &c](const QString& option) {
            Scenario candidate = scenario_;
            if (!c.set(S::in(candidate), option.toStdString()) || !accept(candidate, r, nullptr))
                refresh();
        });
        const bool wide = w->longestOption() > 32;
        add(std::move(row), labelText({}, c.label, c.name, c.needsReset),
            tipText(c.label.empty() ? c.name : c.label, {}, c.doc, {}, c.needsReset), wide);
    }
    for (const Field<T>& f : T::fields()) {
        auto row = std::make_unique<Row>();
        row->key = qualified(section.name, f.info.name);
        row->needsReset = f.info.needsReset;
        auto* w = new ParamRow(QString::fromStdString(row->key), f.info, f.get(S::in(defaults)),
                               f.isFlag(), box);
        row->widget = w;
        row->display = [&f, w](const Scenario& s) { w->display(f.get(S::in(s))); };
        row->differs = [&f](const Scenario& a, const Scenario& b) {
            return f.get(S::in(a)) != f.get(S::in(b));
        };
        row->applies = [&f](const Scenario& s) { return appliesIn(S::in(s), f.info.name); };
        Row* r = row.get();
        connect(w, &ParamRow::edited, this, [this, r, &f, sectionName](double v) {
            // In place, without a copy of the scenario: the old value comes back if refused.
            const double old = f.get(S::in(scenario_));
            f.set(S::in(scenario_), v);
            // The value itself first, by a file's rule: an int member would hold 1.5 as 1.
            const auto value = [&f, sectionName, v] { checkRange(sectionName, f.info, v); };
            if (!admits(scenario_, r, nullptr, value)) {
                f.set(S::in(scenario_), old);
                refresh();
                return;
            }
            if (r->needsReset && f.get(S::in(scenario_)) != old) r->widget->setPendingReset(true);
            refresh();
            post();
        });
        const ParamInfo& in = f.info;
        add(std::move(row), labelText(in.symbol, in.label, in.name, in.needsReset),
            tipText(in.symbol.empty() ? in.name : in.symbol, in.unit, in.doc, in.range.describe(),
                    in.needsReset));
    }
    connect(box, &SectionBox::defaultsRequested, this,
            [this, sectionName] { restoreSectionDefaults(sectionName); });
    sections_.push_back({section.name, controlSectionOf(section),
                         std::is_same_v<T, FuzzyModelParams>, box,
                         [](Scenario& s) { S::in(s) = S::in(defaults); }});
}

// Validates the whole scenario, so cross-field rules (α > β) are checked too; a refused
// value is named under its field (or its section) and the previous one comes back.
bool ControlPanel::admits(const Scenario& candidate, Row* origin, SectionBox* box,
                          const std::function<void()>& checkValue) {
    try {
        if (checkValue) checkValue();
        validate(candidate);
    } catch (const ValidationError& e) {
        refusal_ = tr("Refused: %1").arg(QString::fromUtf8(e.what()));
        if (origin)
            origin->widget->refuse(refusal_);
        else if (box)
            box->setNote(refusal_);
        return false;
    }
    refusal_.clear();
    if (origin) origin->widget->accepted();
    if (box) box->setNote({});
    return true;
}

bool ControlPanel::accept(const Scenario& candidate, Row* origin, SectionBox* box) {
    if (!admits(candidate, origin, box)) return false;
    for (auto& r : rows_) {
        if (!r->differs(scenario_, candidate)) continue;
        r->widget->accepted();
        if (r->needsReset) r->widget->setPendingReset(true);
    }
    const bool fuzzyBefore = usesFuzzyModel();
    const bool kindChanged = candidate.control.controller.kind != scenario_.control.controller.kind;
    scenario_ = candidate;
    if (kindChanged) arrange();
    refresh();
    post();
    if (usesFuzzyModel() != fuzzyBefore) emit fuzzyModelUsed(usesFuzzyModel());
    return true;
}

void ControlPanel::setEditedRun(std::optional<int> id, const QString& name, const QColor& colour) {
    editedRun_ = id;
    edited_->setVisible(id && !name.isEmpty());
    const QString swatch =
        colour.isValid() ? QString("<span style=\"color:%1\">■</span> ").arg(colour.name()) : "";
    const QString text = tr("Settings of: %1<b>%2</b>").arg(swatch, name.toHtmlEscaped());
    if (text != edited_->text()) edited_->setText(text);  // each batch: a layout only if new
}

void ControlPanel::post() {
    if (worker_)
        posted_ = editedRun_ ? worker_->submit(*editedRun_, scenario_) : worker_->submit(scenario_);
    emit scenarioChanged(scenario_);
}

void ControlPanel::refresh() {
    const ControllerEntry& law = controllerEntry(scenario_.control.controller.kind);
    for (const Section& s : sections_) {
        // Presentation mode keeps the controller and the running law's gains only.
        const bool gains = !s.control.empty() && !s.fuzzyModel;
        s.box->setVisible(relevant(law, s.control, s.fuzzyModel) && (gains || !gainsOnly_));
    }
    for (auto& r : rows_) {
        r->display(scenario_);
        const bool applies = r->applies(scenario_);
        r->box->form()->setRowVisible(r->widget, applies);
        r->box->form()->setRowVisible(r->label, applies);  // its own row when wide
    }
}

// The controller, then the gain sections in the order the law lists them, then the rest
// by rank; sections the law does not read stay in place, hidden.
void ControlPanel::setGainsOnly(bool on) {
    gainsOnly_ = on;
    fitSpinWidths();
    refresh();
}

void ControlPanel::arrange() {
    const ControllerEntry& law = controllerEntry(scenario_.control.controller.kind);
    // The law's sections come in file order, which stable_sort keeps.
    auto order = [&](const Section& s) {
        return std::pair(rank(s.name, s.control), law.reads(s.control) ? 0 : 1);
    };
    std::vector<const Section*> sorted;
    for (const Section& s : sections_) sorted.push_back(&s);
    std::stable_sort(sorted.begin(), sorted.end(),
                     [&](const Section* a, const Section* b) { return order(*a) < order(*b); });
    for (const Section* s : sorted) sectionsLayout_->removeWidget(s->box);
    for (const Section* s : sorted) sectionsLayout_->addWidget(s->box);
}

void ControlPanel::restoreSectionDefaults(std::string_view name) {
    for (const Section& s : sections_) {
        if (s.name != name) continue;
        Scenario candidate = scenario_;
        s.restoreDefaults(candidate);
        if (!accept(candidate, nullptr, s.box)) refresh();
        return;
    }
}

void ControlPanel::restoreAllDefaults() {
    if (!accept(Scenario{}, nullptr, nullptr)) refresh();
}

void ControlPanel::setScenario(const Scenario& s) {
    const bool fuzzyBefore = usesFuzzyModel();
    const bool kindChanged = s.control.controller.kind != scenario_.control.controller.kind;
    scenario_ = s;
    for (auto& r : rows_) r->widget->accepted();
    for (const Section& sec : sections_) sec.box->setNote({});
    refusal_.clear();
    if (kindChanged) arrange();
    refresh();
    if (usesFuzzyModel() != fuzzyBefore) emit fuzzyModelUsed(usesFuzzyModel());
}

void ControlPanel::resetApplied() {
    for (auto& r : rows_) r->widget->setPendingReset(false);
}

QString ControlPanel::refusal() const {
    return refusal_;
}

bool ControlPanel::usesFuzzyModel() const {
    return sa::usesFuzzyModel(scenario_.control.controller.kind);
}

}  // namespace sa::ui
