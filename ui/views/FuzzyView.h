#pragma once
/// @file FuzzyView.h
/// The type-2 fuzzy nominal model at work: the IT2 membership functions of both
/// inputs with the footprint of uncertainty shaded, the current inputs, each
/// rule's firing interval, and the model's error against the exact one.

#include <QPixmap>
#include <QWidget>
#include <memory>
#include <vector>

#include "fuzzy/FuzzyNominalModel.h"

namespace sa::ui {

class FuzzyView : public QWidget {
    Q_OBJECT
  public:
    explicit FuzzyView(QWidget* parent = nullptr);
    ~FuzzyView() override;

    /// Rebuilds the model when the nominal arm or the fuzzy settings changed.
    void setModel(const ArmParams& nominal, const FuzzyModelParams& params);
    /// The current inputs (q1, q2), rad.
    void setInputs(double q1, double q2);
    [[nodiscard]] std::pair<double, double> inputs() const { return {q1_, q2_}; }
    [[nodiscard]] QSize sizeHint() const override { return {420, 360}; }

  protected:
    void paintEvent(QPaintEvent*) override;
    void changeEvent(QEvent* e) override;

  private:
    void drawSets(QPainter& p, const QRectF& r, const std::vector<It2Set>& sets) const;
    void drawInput(QPainter& p, const QRectF& r, double x, const QString& name) const;
    void drawFirings(QPainter& p, const QRectF& r) const;

    ArmParams nominal_;
    FuzzyModelParams params_;
    std::unique_ptr<FuzzyNominalModel> model_;
    ModelError error_;
    double q1_ = 0.0, q2_ = 0.0;
    std::vector<Firing> firings_;
    // The membership functions do not move while the arm does: drawn once per
    // model and size, then copied under each frame's inputs and firings.
    QPixmap sets_;
};

}  // namespace sa::ui
