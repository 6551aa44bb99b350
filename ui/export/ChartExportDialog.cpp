#include "export/ChartExportDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>

#include "plot/Palette.h"

namespace sa::ui {

namespace {
constexpr double kMmPerInch = 25.4;
}

ChartExportDialog::ChartExportDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Export charts"));
    setMinimumWidth(560);  // the folder's path readable
    auto* form = new QFormLayout(this);

    dir_ = new QLineEdit(QDir::current().filePath("charts"));
    dir_->setObjectName("exportDir");
    auto* browse = new QPushButton(tr("Browse…"));
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString d =
            QFileDialog::getExistingDirectory(this, tr("Export charts to"), dir_->text());
        if (!d.isEmpty()) dir_->setText(d);
    });
    auto* dirRow = new QHBoxLayout;
    dirRow->addWidget(dir_, 1);
    dirRow->addWidget(browse);
    form->addRow(tr("Folder"), dirRow);

    which_ = new QComboBox;
    which_->setObjectName("exportWhich");
    which_->addItem(tr("Every chart shown"), QString());
    const char* titles[] = {"Joint positions",     "Tracking errors", "Torques",
                            "Sliding variables S", "Phase plane",     "The law's own state"};
    for (int c = 0; c < ChartPanel::ChartCount; ++c)
        which_->addItem(tr(titles[c]), QString(ChartPanel::stem(ChartPanel::Chart(c))));
    form->addRow(tr("Charts"), which_);

    png_ = new QCheckBox(tr("PNG"));
    png_->setChecked(true);
    svg_ = new QCheckBox(tr("SVG"));
    pdf_ = new QCheckBox(tr("PDF"));
    auto* formats = new QHBoxLayout;
    formats->addWidget(png_);
    formats->addWidget(svg_);
    formats->addWidget(pdf_);
    formats->addStretch();
    form->addRow(tr("Formats"), formats);

    unit_ = new QComboBox;
    unit_->setObjectName("exportUnit");
    unit_->addItem(tr("pixels"));
    unit_->addItem(tr("millimetres"));
    width_ = new QDoubleSpinBox;
    height_ = new QDoubleSpinBox;
    for (QDoubleSpinBox* b : {width_, height_}) b->setDecimals(0);
    width_->setObjectName("exportWidth");
    height_->setObjectName("exportHeight");
    auto* sizeRow = new QHBoxLayout;
    sizeRow->addWidget(width_);
    sizeRow->addWidget(new QLabel("×"));
    sizeRow->addWidget(height_);
    sizeRow->addWidget(unit_);
    sizeRow->addStretch();
    form->addRow(tr("Size"), sizeRow);

    dpi_ = new QDoubleSpinBox;
    dpi_->setObjectName("exportDpi");
    dpi_->setDecimals(0);
    dpi_->setRange(kMinFigureDpi, kMaxFigureDpi);
    dpi_->setSuffix(tr(" dpi"));
    form->addRow(tr("Resolution"), dpi_);

    range_ = new QComboBox;
    range_->addItem(tr("The time window shown"));
    range_->addItem(tr("The whole run"));
    form->addRow(tr("Time"), range_);

    summary_ = new QLabel;
    summary_->setWordWrap(true);
    form->addRow(summary_);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    ok_ = buttons->button(QDialogButtonBox::Ok);
    ok_->setText(tr("Export"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);

    connect(unit_, &QComboBox::currentIndexChanged, this, &ChartExportDialog::unitChanged);
    for (QDoubleSpinBox* b : {width_, height_, dpi_})
        connect(b, &QDoubleSpinBox::valueChanged, this, &ChartExportDialog::updateSummary);
    for (QCheckBox* b : {png_, svg_, pdf_})
        connect(b, &QCheckBox::toggled, this, &ChartExportDialog::updateSummary);
    setOptions(ChartExportOptions{});
}

bool ChartExportDialog::millimetres() const {
    return unit_->currentIndex() == 1;
}

// The fields keep the figure's pixels; they show them in the unit chosen.
void ChartExportDialog::unitChanged() {
    const double k = dpi_->value() / kMmPerInch;
    const QSignalBlocker bw(width_), bh(height_);
    if (millimetres()) {
        const double w = width_->value() / k, h = height_->value() / k;
        for (QDoubleSpinBox* b : {width_, height_}) {
            b->setRange(kMinFigurePixels / k, kMaxFigurePixels / k);
            b->setDecimals(1);
            b->setSuffix(tr(" mm"));
        }
        width_->setValue(w);
        height_->setValue(h);
    } else {
        const double w = width_->value() * k, h = height_->value() * k;
        for (QDoubleSpinBox* b : {width_, height_}) {
            b->setRange(kMinFigurePixels, kMaxFigurePixels);
            b->setDecimals(0);
            b->setSuffix(tr(" px"));
        }
        width_->setValue(w);
        height_->setValue(h);
    }
    updateSummary();
}

ChartExportOptions ChartExportDialog::options() const {
    ChartExportOptions o;
    o.dir = dir_->text();
    o.size.dpi = dpi_->value();
    const double k = millimetres() ? o.size.dpi / kMmPerInch : 1.0;
    o.size.pixels = QSize(qRound(width_->value() * k), qRound(height_->value() * k));
    if (const auto c = chartByStem(which_->currentData().toString())) o.charts = {*c};
    o.png = png_->isChecked();
    o.svg = svg_->isChecked();
    o.pdf = pdf_->isChecked();
    o.wholeRun = range_->currentIndex() == 1;
    return o;
}

void ChartExportDialog::setOptions(const ChartExportOptions& o) {
    const QSignalBlocker bu(unit_);
    unit_->setCurrentIndex(0);
    for (QDoubleSpinBox* b : {width_, height_}) {
        b->setRange(kMinFigurePixels, kMaxFigurePixels);
        b->setSuffix(tr(" px"));
    }
    dir_->setText(o.dir.isEmpty() ? dir_->text() : o.dir);
    width_->setValue(o.size.pixels.width());
    height_->setValue(o.size.pixels.height());
    dpi_->setValue(o.size.dpi);
    which_->setCurrentIndex(
        o.charts.size() == 1 ? which_->findData(QString(ChartPanel::stem(o.charts.front()))) : 0);
    png_->setChecked(o.png);
    svg_->setChecked(o.svg);
    pdf_->setChecked(o.pdf);
    range_->setCurrentIndex(o.wholeRun ? 1 : 0);
    updateSummary();
}

// The figure in both units, and why it cannot be exported, if it cannot.
void ChartExportDialog::updateSummary() {
    const ChartExportOptions o = options();
    QString why = figureSizeProblem(o.size);
    if (why.isEmpty() && !o.png && !o.svg && !o.pdf) why = tr("choose PNG, SVG or PDF");
    const double mm = kMmPerInch / o.size.dpi;
    const QString text = tr("%1 × %2 px, %3 × %4 mm at %5 dpi")
                             .arg(o.size.pixels.width())
                             .arg(o.size.pixels.height())
                             .arg(o.size.pixels.width() * mm, 0, 'f', 1)
                             .arg(o.size.pixels.height() * mm, 0, 'f', 1)
                             .arg(o.size.dpi);
    summary_->setText(why.isEmpty() ? text
                                    : text + "<br><span style='color:" +
                                          colour::hex(colour::kAlert) + "'>" + why + "</span>");
    ok_->setEnabled(why.isEmpty());
}

}  // namespace sa::ui
