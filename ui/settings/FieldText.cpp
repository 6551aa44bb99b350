#include "settings/FieldText.h"

#include <QObject>
#include <QRegularExpression>

namespace sa::ui {

namespace {
QString str(std::string_view s) {
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}
}  // namespace

bool relevant(const ControllerEntry& law, ControlSections control, bool fuzzyModelSection) {
    if (fuzzyModelSection) return law.fuzzyModel;
    return !isGainSection(control) || law.reads(control);
}

int rank(std::string_view section, ControlSections control) {
    if (control == sectionsOf<&ControlParams::controller>()) return 0;
    if (isGainSection(control)) return 1;
    if (section == "disturbance") return 2;
    if (section == "uncertainty") return 3;
    return 4;
}

QString labelText(std::string_view symbol, std::string_view label, std::string_view name,
                  bool needsReset) {
    QString words = str(label.empty() ? name : label);
    QString text;
    if (symbol.empty()) {
        if (!words.isEmpty()) words[0] = words[0].toUpper();
        text = words.toHtmlEscaped();
    } else {
        // "k_p" of the tables is k with a subscript p, as the paper prints it.
        QString sym = str(symbol).toHtmlEscaped();
        sym.replace(QRegularExpression("_(\\w+)"), "<sub>\\1</sub>");
        text = "<i>" + sym + "</i>&nbsp;" + words.toHtmlEscaped();
    }
    return needsReset ? text + "&nbsp;⟲" : text;
}

QString tipText(std::string_view title, std::string_view unit, std::string_view doc,
                const std::string& range, bool needsReset) {
    return QString("<b>%1</b> %2<br>%3%4%5")
        .arg(str(title).toHtmlEscaped(), unit.empty() ? "" : "[" + str(unit) + "]",
             str(doc).toHtmlEscaped(), range.empty() ? "" : "<br>range " + str(range),
             needsReset ? QObject::tr("<br>⟲ Applies at the next reset.") : "");
}

}  // namespace sa::ui
