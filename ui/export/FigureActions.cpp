#include "export/FigureActions.h"

#include <QAction>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>

#include "export/ChartExportDialog.h"
#include "export/ClipRecorder.h"
#include "export/FigureScene.h"
#include "io/ExportRecord.h"
#include "plot/Palette.h"

namespace sa::ui {

FigureActions::FigureActions(FigureScene& scene, QMenu* file)
    : QObject(&scene.sceneWidget()), scene_(scene) {
    recorder_ = new ClipRecorder(scene);
    QAction* charts =
        file->addAction(tr("Export c&harts (PNG, SVG, PDF)…"), QKeySequence(tr("Ctrl+Shift+E")),
                        this, &FigureActions::exportCharts);
    charts->setObjectName("exportCharts");
    record_ = file->addAction(tr("Record c&lip…"), QKeySequence(tr("Ctrl+Shift+R")), this,
                              &FigureActions::toggleRecording);
    record_->setObjectName("recordClip");
    indicator_ = new QLabel;
    indicator_->setObjectName("recordingIndicator");
    indicator_->setProperty(ClipRecorder::kNotFilmed, true);  // seen live, not in the clip
    indicator_->setStyleSheet(colour::textIn(colour::kAlert) + " font-weight: bold;");
    indicator_->hide();
    scene_.sceneStatus()->addPermanentWidget(indicator_);
    connect(recorder_, &ClipRecorder::progressed, this, &FigureActions::showRecording);
    connect(recorder_, &ClipRecorder::failed, this, [this](const QString& m) {
        showRecording();
        QMessageBox::warning(&scene_.sceneWidget(), tr("Record clip"),
                             tr("Recording stopped: %1").arg(m));
    });
}

void FigureActions::exportCharts() {
    ChartExportDialog dialog(&scene_.sceneWidget());
    dialog.setOptions(last_);
    if (dialog.exec() != QDialog::Accepted) return;
    last_ = dialog.options();
    scene_.refreshFrame();
    QString error;
    const std::optional<QStringList> files =
        ui::exportCharts(scene_.charts(), scene_.runs(), last_, &error);
    if (!files) {
        QMessageBox::warning(&scene_.sceneWidget(), tr("Export charts"), error);
        return;
    }
    QStringList names;
    for (const QString& f : *files) names << QFileInfo(f).fileName();
    QMessageBox::information(&scene_.sceneWidget(), tr("Export charts"),
                             tr("%1 files written to %2:\n\n%3")
                                 .arg(files->size())
                                 .arg(QDir::toNativeSeparators(last_.dir), names.join('\n')));
}

void FigureActions::toggleRecording() {
    if (recorder_->recording()) {
        QString error;
        const QString path = recorder_->path();
        const long frames = recorder_->frames();
        const double seconds = frames / double(recorder_->fps());
        if (!recorder_->stop(&error))
            QMessageBox::warning(&scene_.sceneWidget(), tr("Record clip"), error);
        else
            scene_.sceneStatus()->showMessage(
                tr("Clip written: %1 (%2 frames, %3 s) and its record %4")
                    .arg(path)
                    .arg(frames)
                    .arg(seconds, 0, 'f', 2)
                    .arg(QFileInfo(io::recordPathFor(path)).fileName()),
                10000);
        showRecording();
        return;
    }
    QDialog ask(&scene_.sceneWidget());
    ask.setWindowTitle(tr("Record clip"));
    auto* form = new QFormLayout(&ask);
    auto* file = new QLineEdit(QDir::current().filePath("clip.webm"));
    auto* browse = new QPushButton(tr("Browse…"));
    connect(browse, &QPushButton::clicked, &ask, [&] {
        const QString f = QFileDialog::getSaveFileName(
            &ask, tr("Record clip"), file->text(),
            tr("WebM video (*.webm);;MP4 video (*.mp4);;Animated GIF (*.gif)"));
        if (!f.isEmpty()) file->setText(f);
    });
    auto* row = new QHBoxLayout;
    row->addWidget(file, 1);
    row->addWidget(browse);
    form->addRow(tr("File"), row);
    auto* area = new QComboBox;
    area->addItem(tr("The whole window"));
    area->addItem(tr("The arm and the charts"));
    form->addRow(tr("Area"), area);
    form->addRow(
        new QLabel(tr("One second of clip is one second of simulated time; "
                      "nothing is recorded while paused.")));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Record"));
    connect(buttons, &QDialogButtonBox::accepted, &ask, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &ask, &QDialog::reject);
    form->addRow(buttons);
    if (ask.exec() != QDialog::Accepted) return;
    QString error;
    const auto which =
        area->currentIndex() == 1 ? ClipRecorder::Area::View : ClipRecorder::Area::Window;
    if (!recorder_->start(file->text(), which, &error))
        QMessageBox::warning(&scene_.sceneWidget(), tr("Record clip"), error);
    showRecording();
}

void FigureActions::showRecording() {
    const bool on = recorder_->recording();
    record_->setText(on ? tr("Stop recording") : tr("Record c&lip…"));
    indicator_->setVisible(on);
    if (on)
        indicator_->setText(tr("● REC %1 s, %2 frames")
                                .arg(recorder_->seconds(), 0, 'f', 1)
                                .arg(recorder_->frames()));
}

}  // namespace sa::ui
