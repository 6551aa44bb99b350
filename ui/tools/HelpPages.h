#pragma once
/// @file HelpPages.h
/// Help > Keyboard shortcuts and Help > User guide. The shortcuts are read from the
/// window's own actions, so the page cannot go stale; the guide is docs/window.md,
/// built into the program.

#include <QString>

#include <utility>
#include <vector>

class QWidget;

namespace sa::ui {

/// Every action of window's menus (and their submenus) that has a shortcut: its
/// menu path ("Simulation > Run") and its shortcuts in the platform's text ("Space").
[[nodiscard]] std::vector<std::pair<QString, QString>> shortcutRows(const QWidget& window);

/// The user guide as Markdown: docs/window.md without its images.
[[nodiscard]] QString userGuideMarkdown();

/// Opens the two pages as non-modal dialogs over parent.
void showShortcuts(QWidget& window);
void showUserGuide(QWidget& parent);

}  // namespace sa::ui
