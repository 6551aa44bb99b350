#include "export/ClipRecorder.h"

#include <QBackingStore>
#include <QCoreApplication>
#include <QDir>
#include <QEvent>
#include <QFile>
#include <QFileInfo>
#include <QPainter>
#include <QVariant>
#include <QWidget>
#include <algorithm>
#include <cmath>

#include "export/FigureScene.h"
#include "io/ExportRecord.h"
#include "io/StagedFiles.h"
#include "plot/ChartPanel.h"
#include "runs/RunRecord.h"

namespace sa::ui {

namespace {
// Frame k is due once the clip's time exceeds k / fps by more than this part of a frame:
// a stop at 2 s (or a rounding error past it) at 60 fps makes 120 frames, not 121.
constexpr double kFrameSlack = 1e-3;

long framesDue(double clipTime, int fps) {
    return std::max(0L, long(std::ceil(clipTime * fps - kFrameSlack)));
}
}  // namespace

ClipRecorder::ClipRecorder(FigureScene& scene) : QObject(&scene.sceneWidget()), scene_(scene) {
    scene_.onBatchTaken(this, [this](double t) { take(t); });
}

ClipRecorder::~ClipRecorder() = default;

QWidget& ClipRecorder::area() const {
    QWidget* view = scene_.sceneView();
    return area_ == Area::View && view ? *view : scene_.sceneWidget();
}

QString ClipRecorder::recordProblem(const QString& path) {
    const QFileInfo record(io::recordPathFor(path));
    const qsizetype bytes = QFile::encodeName(record.fileName()).size();
    const long most = io::longestName(record.absolutePath());
    if (bytes > most)
        return QStringLiteral(
                   "its record's name would be %1 bytes, more than the %2 a file name can have "
                   "here")
            .arg(bytes)
            .arg(most);
    if (record.isDir()) return "its record " + record.fileName() + " is a folder";
    return {};
}

bool ClipRecorder::start(const QString& path, Area area, QString* error) {
    if (const QString why = recordProblem(path); !why.isEmpty()) {
        if (error) *error = path + ": " + why;
        return false;
    }
    area_ = area;
    // A shown window painted into a raster backing store is recorded as it paints; else
    // (hidden, or another kind of surface) each frame is the area rendered anew.
    QWidget& window = scene_.sceneWidget();
    QBackingStore* store = window.backingStore();
    fromPaint_ = window.isVisible() && store && store->paintDevice() &&
                 store->paintDevice()->devType() == QInternal::Image;
    paintNow();
    const QImage first = capture();
    const io::ExportRecord record =
        recordRuns(scene_.runs(), "clip", scene_.simTime(), scene_.simTime());
    if (!encoder_.open(path, first.size(), kVideoRate,
                       QString::fromStdString(io::exportCaption(record)),
                       io::exportRecordJson(record), error))
        return false;
    startTime_ = lastTime_ = scene_.simTime();
    clipTime_ = 0.0;
    if (fromPaint_) window.installEventFilter(this);
    return true;
}

QImage ClipRecorder::capture() {
    QImage frame;
    if (fromPaint_) {
        const auto* image =
            static_cast<const QImage*>(scene_.sceneWidget().backingStore()->paintDevice());
        const qreal dpr = image->devicePixelRatio();
        const QRect r(area().mapTo(&scene_.sceneWidget(), QPoint(0, 0)) * dpr, area().size() * dpr);
        frame = image->copy(r);
    } else {
        scene_.refreshFrame();
        frame = area().grab().toImage();
        // Rendering the charts' views into the grab takes the region they had still to
        // paint on screen: the whole area is painted again at the next update.
        area().update();
    }
    blankUnfilmed(frame);
    return frame;
}

void ClipRecorder::blankUnfilmed(QImage& frame) const {
    QWidget& window = scene_.sceneWidget();
    const QPoint origin = area().mapTo(&window, QPoint(0, 0));
    QPainter p;
    for (const QWidget* w : window.findChildren<QWidget*>()) {
        if (!w->property(kNotFilmed).toBool() || !w->isVisible()) continue;
        if (!p.isActive()) p.begin(&frame);  // in the area's logical pixels
        const QWidget* under = w->parentWidget() ? w->parentWidget() : &window;
        p.fillRect(QRect(w->mapTo(&window, QPoint(0, 0)) - origin, w->size()),
                   under->palette().window());
    }
}

bool ClipRecorder::eventFilter(QObject* watched, QEvent* e) {
    if (watched != &scene_.sceneWidget() || e->type() != QEvent::UpdateRequest || painting_)
        return false;
    if (framesDue(clipTime_, encoder_.fps()) <= encoder_.frames()) return false;
    // Frames are due: this paint draws the latest batch (what the frame timer would do a
    // moment later), then they take it.
    paintNow();
    addOrFail();
    return true;
}

void ClipRecorder::take(double simTime) {
    if (!recording()) return;
    // A reset goes back in time: the clip goes on from there.
    clipTime_ += std::max(0.0, simTime - lastTime_);
    lastTime_ = simTime;
    if (!fromPaint_) addOrFail();  // else at the window's next paint
}

void ClipRecorder::addOrFail() {
    QString error;
    if (recording() && !addDue(framesDue(clipTime_, encoder_.fps()), &error)) {
        abandon();
        emit failed(error);
    }
}

// The frames up to `due`, all of them the area as it is drawn now.
bool ClipRecorder::addDue(long due, QString* error) {
    if (due <= encoder_.frames()) return true;
    const QImage frame = capture();
    while (encoder_.frames() < due)
        if (!encoder_.add(frame, error)) return false;
    emit progressed(encoder_.frames(), clipTime_);
    return true;
}

// The window brought up to date and painted now, as a frame of its own would be.
void ClipRecorder::paintNow() {
    scene_.refreshFrame();
    if (!fromPaint_) return;  // capture() renders it anew
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    scene_.charts().flushChanges();
    painting_ = true;
    QEvent update(QEvent::UpdateRequest);
    QCoreApplication::sendEvent(&scene_.sceneWidget(), &update);
    painting_ = false;
}

bool ClipRecorder::stop(QString* error) {
    if (!recording()) return false;
    paintNow();  // the last frames show the end
    // The clip lasts what the run did (one frame at least).
    if (!addDue(std::max(1L, framesDue(clipTime_, encoder_.fps())), error)) {
        abandon();
        return false;
    }
    scene_.sceneWidget().removeEventFilter(this);
    io::ExportRecord record = recordRuns(scene_.runs(), "clip", startTime_, lastTime_);
    record.files.push_back(QFileInfo(encoder_.path()).fileName().toStdString());
    return encoder_.finish(error, io::recordPathFor(encoder_.path()), io::exportRecordJson(record));
}

void ClipRecorder::abandon() {
    scene_.sceneWidget().removeEventFilter(this);
    encoder_.abandon();
}

}  // namespace sa::ui
