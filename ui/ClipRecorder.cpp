#include "ClipRecorder.h"

#include <QFileInfo>
#include <QDir>
#include <algorithm>
#include <cmath>

#include "MainWindow.h"
#include "RunRecord.h"
#include "io/ExportRecord.h"

namespace sa::ui {

namespace {
// Frame k is due once the clip's time exceeds k / fps by more than this part of a frame:
// a stop at 2 s (or a rounding error past it) at 60 fps makes 120 frames, not 121.
constexpr double kFrameSlack = 1e-3;

long framesDue(double clipTime, int fps) {
    return std::max(0L, long(std::ceil(clipTime * fps - kFrameSlack)));
}
}  // namespace

ClipRecorder::ClipRecorder(MainWindow& w) : QObject(&w), w_(w) {
    connect(&w_, &MainWindow::batchTaken, this, [this](double t, quint64) { take(t); });
}

ClipRecorder::~ClipRecorder() = default;

bool ClipRecorder::parseArea(const QString& name, Area* area) {
    if (name == "window")
        *area = Area::Window;
    else if (name == "view")
        *area = Area::View;
    else
        return false;
    return true;
}

QWidget& ClipRecorder::area() const {
    QWidget* view = w_.centralWidget();
    return area_ == Area::View && view ? *view : static_cast<QWidget&>(w_);
}

bool ClipRecorder::start(const QString& path, Area area, QString* error) {
    area_ = area;
    w_.refreshFrame();
    const io::ExportRecord record = recordRuns(w_.runs(), "clip", w_.simTime(), w_.simTime());
    const QImage first = this->area().grab().toImage();
    if (!encoder_.open(path, first.size(), kVideoRate,
                       QString::fromStdString(io::exportCaption(record)),
                       io::exportRecordJson(record), error))
        return false;
    startTime_ = lastTime_ = w_.simTime();
    clipTime_ = 0.0;
    return true;
}

void ClipRecorder::take(double simTime) {
    if (!recording()) return;
    // A reset goes back in time: the clip goes on from there.
    clipTime_ += std::max(0.0, simTime - lastTime_);
    lastTime_ = simTime;
    QString error;
    if (!addDue(framesDue(clipTime_, encoder_.fps()), &error)) {
        abandon();
        emit failed(error);
    }
}

// The frames up to `due`, all of them the window as it is drawn now.
bool ClipRecorder::addDue(long due, QString* error) {
    if (due <= encoder_.frames()) return true;
    w_.refreshFrame();
    const QImage frame = area().grab().toImage();
    while (encoder_.frames() < due)
        if (!encoder_.add(frame, error)) return false;
    emit progressed(encoder_.frames(), clipTime_);
    return true;
}

bool ClipRecorder::stop(QString* error) {
    if (!recording()) return false;
    // The clip lasts what the run did (one frame at least).
    if (!addDue(std::max(1L, framesDue(clipTime_, encoder_.fps())), error)) {
        abandon();
        return false;
    }
    io::ExportRecord record = recordRuns(w_.runs(), "clip", startTime_, lastTime_);
    record.files.push_back(QFileInfo(encoder_.path()).fileName().toStdString());
    const QFileInfo info(encoder_.path());
    const QString beside = info.dir().filePath(info.completeBaseName() + ".json");
    return encoder_.finish(error, beside, io::exportRecordJson(record));
}

void ClipRecorder::abandon() {
    encoder_.abandon();
}

}  // namespace sa::ui
