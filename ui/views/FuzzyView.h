#pragma once
/// @file FuzzyView.h
/// The type-2 fuzzy nominal model at work: the IT2 membership functions of both
/// inputs with the footprint of uncertainty shaded, the current inputs, each
/// rule's firing interval, and the model's error against the exact one.

#include <QPixmap>
#include <QRectF>
#include <QString>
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

    /// A text the view draws: where, aligned by flags (Qt::AlignmentFlag, TextWordWrap).
    struct Label {
        QRectF rect;
        QString text;
        int flags = 0;
    };
    /// Every text of the view at its size and font: the plots' titles, their axes'
    /// names and ticks, the rules' names under their bars and the model's error.
    [[nodiscard]] std::vector<Label> labels() const;

  protected:
    void paintEvent(QPaintEvent*) override;
    void changeEvent(QEvent* e) override;

  private:
    // The three plots (q1's sets, q2's sets, the rules' firings), from the font and size.
    struct Layout {
        QRectF in1, in2, firings;
        double line = 0.0;  // a text line's height
    };
    [[nodiscard]] Layout layout() const;
    [[nodiscard]] QString errorText() const;
    void drawSets(QPainter& p, const QRectF& r, const std::vector<It2Set>& sets) const;
    void drawInput(QPainter& p, const QRectF& r, double x) const;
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
