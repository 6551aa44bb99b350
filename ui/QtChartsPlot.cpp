// The Plot interface on Qt Charts; the only file that includes Qt Charts.
#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>
#include <vector>

#include "Plot.h"

namespace sa::ui {

namespace {

class QtChartsPlot final : public Plot {
  public:
    QtChartsPlot(const QString& title, const QString& xLabel, const QString& yLabel,
                 QWidget* parent)
        : chart_(new QChart), view_(new QChartView(chart_, parent)) {
        chart_->setTitle(title);
        chart_->setAnimationOptions(QChart::NoAnimation);
        chart_->legend()->setAlignment(Qt::AlignTop);
        chart_->setMargins(QMargins(4, 4, 4, 4));
        x_ = new QValueAxis;
        y_ = new QValueAxis;
        x_->setTitleText(xLabel);
        y_->setTitleText(yLabel);
        x_->setLabelFormat("%g");
        y_->setLabelFormat("%g");
        chart_->addAxis(x_, Qt::AlignBottom);
        chart_->addAxis(y_, Qt::AlignLeft);
        // Antialiased lines cost several times more to draw; live charts need the frames.
        view_->setRenderHint(QPainter::Antialiasing, false);
        view_->setMinimumSize(240, 160);
    }

    int addSeries(const QString& name, const QColor& color, bool dashed) override {
        auto* s = new QLineSeries;
        s->setName(name);
        QPen pen(color);
        pen.setWidthF(1.5);
        if (dashed) pen.setStyle(Qt::DashLine);
        s->setPen(pen);
        s->setUseOpenGL(false);  // raster: offscreen runs and grabs need it (NOTES §5)
        chart_->addSeries(s);
        s->attachAxis(x_);
        s->attachAxis(y_);
        series_.push_back(s);
        return static_cast<int>(series_.size()) - 1;
    }

    void setPoints(int i, const QList<QPointF>& points) override { series_.at(i)->replace(points); }
    void setXRange(double min, double max, bool nice) override {
        x_->setRange(min, max);
        if (nice) x_->applyNiceNumbers();
    }
    void setYRange(double min, double max) override {
        y_->setRange(min, max);
        y_->applyNiceNumbers();  // round tick labels
    }
    [[nodiscard]] qsizetype pointCount(int i) const override { return series_.at(i)->count(); }
    [[nodiscard]] QList<QPointF> points(int i) const override { return series_.at(i)->points(); }
    [[nodiscard]] int seriesCount() const override { return static_cast<int>(series_.size()); }
    [[nodiscard]] QString title() const override { return chart_->title(); }
    [[nodiscard]] QWidget* widget() override { return view_; }

  private:
    QChart* chart_;  // owned by view_
    QChartView* view_;
    QValueAxis* x_ = nullptr;
    QValueAxis* y_ = nullptr;
    std::vector<QLineSeries*> series_;
};

}  // namespace

std::unique_ptr<Plot> makePlot(const QString& title, const QString& xLabel, const QString& yLabel,
                               QWidget* parent) {
    return std::make_unique<QtChartsPlot>(title, xLabel, yLabel, parent);
}

}  // namespace sa::ui
