#pragma once
/// @file ChoiceRow.h
/// A choice as a list: each option by its title with its name beside, "Saturation
/// sat(S/φ) (sat)", or by its name where it has no title.

#include <span>
#include <string_view>

#include "settings/FieldRow.h"

class QComboBox;

namespace sa::ui {

/// The list of one choice.
class ChoiceRow : public FieldRow {
    Q_OBJECT
  public:
    /// titles[i] is option i's title ("" or missing: none).
    ChoiceRow(const QString& key, std::span<const std::string_view> options,
              std::span<const std::string_view> titles, QWidget* parent = nullptr);

    /// Selects the option called name; emits nothing.
    void display(std::string_view name);
    /// The characters of the longest option as the list shows it.
    [[nodiscard]] int longestOption() const;

  signals:
    /// The user chose the option called name.
    void chosen(const QString& name);

  private:
    void tellCurrent();

    QComboBox* combo_ = nullptr;
};

}  // namespace sa::ui
