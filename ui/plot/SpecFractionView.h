#pragma once
/// @file SpecFractionView.h
/// The fraction of a sweep's runs that meet a spec, per controller, each with its
/// 95 % Clopper–Pearson interval as a whisker: the robustness figure of a Monte Carlo
/// sweep.

#include <QString>
#include <QWidget>

#include <vector>

#include "math/ClopperPearson.h"

namespace sa::ui {

struct SpecFraction {
    QString controller;
    std::size_t met = 0, runs = 0;
    ProportionInterval interval;  ///< of met / runs; unused when runs is 0
};

class SpecFractionView : public QWidget {
  public:
    explicit SpecFractionView(QWidget* parent = nullptr);
    void setData(QString title, std::vector<SpecFraction> rows);

  protected:
    void paintEvent(QPaintEvent*) override;

  private:
    QString title_;
    std::vector<SpecFraction> rows_;
};

}  // namespace sa::ui
