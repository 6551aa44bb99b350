#include "window/SavedSettings.h"

#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSettings>

#include "io/ScenarioIo.h"

namespace sa::ui {

namespace {

// Moves the unreadable file aside; the notice names both files and the reason.
QString setAside(const QString& file, const QString& reason) {
    const QString aside = file + ".corrupt";
    QFile::remove(aside);
    const bool moved = QFile::rename(file, aside);
    if (!moved) QFile::remove(file);
    return QStringLiteral(
               "The saved settings %1 could not be read (%2); started from the "
               "defaults%3")
        .arg(file, reason,
             moved ? QStringLiteral(", the old file is kept as ") + aside : QString());
}

}  // namespace

Scenario readSavedScenario(QString* notice) {
    notice->clear();
    QString file, reason;
    Scenario start;
    {
        QSettings s;
        file = s.fileName();
        // The INI reader is lenient: garbage reads as odd keys, not as an error. A file
        // is this program's when it holds one of the window's groups and only keys
        // that are plain names.
        static const QRegularExpression plain(QStringLiteral("^[A-Za-z0-9_]+(/[A-Za-z0-9_]+)*$"));
        bool ours = false, odd = false;
        for (const QString& key : s.allKeys()) {
            ours = ours || key.startsWith("scenario/") || key.startsWith("window/") ||
                   key.startsWith("view/");
            odd = odd || !plain.match(key).hasMatch();
        }
        const QByteArray json = s.value("scenario/last").toByteArray();
        if (s.status() == QSettings::FormatError ||
            ((odd || !ours) && QFileInfo(file).size() > 0)) {
            reason = QStringLiteral("not a settings file of this program");
        } else if (!json.isEmpty()) {
            try {
                start = io::parseScenario(json, "scenario/last").scenario;
            } catch (const io::ScenarioError& e) {
                reason = QString::fromUtf8(e.what());
            }
        }
    }
    if (reason.isEmpty()) return start;
    *notice = setAside(file, reason);
    return Scenario{};
}

}  // namespace sa::ui
