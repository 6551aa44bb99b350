#pragma once
/// @file ChartExportDialog.h
/// File > Export charts…: where, which charts, PNG, SVG and/or PDF, the size in px or mm and
/// the resolution in dpi, the time window or the whole run.

#include <QDialog>

#include "export/ChartExport.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace sa::ui {

class ChartExportDialog : public QDialog {
    Q_OBJECT
  public:
    explicit ChartExportDialog(QWidget* parent = nullptr);

    /// The options as the fields read now.
    [[nodiscard]] ChartExportOptions options() const;
    /// Fills the fields (the last export's options).
    void setOptions(const ChartExportOptions& o);

  private:
    void unitChanged();
    void updateSummary();
    [[nodiscard]] bool millimetres() const;

    QLineEdit* dir_ = nullptr;
    QComboBox* which_ = nullptr;
    QCheckBox* png_ = nullptr;
    QCheckBox* svg_ = nullptr;
    QCheckBox* pdf_ = nullptr;
    QComboBox* unit_ = nullptr;
    QDoubleSpinBox* width_ = nullptr;
    QDoubleSpinBox* height_ = nullptr;
    QDoubleSpinBox* dpi_ = nullptr;
    QComboBox* range_ = nullptr;
    QLabel* summary_ = nullptr;
    QPushButton* ok_ = nullptr;
};

}  // namespace sa::ui
