#pragma once
/// @file ClipRecorder.h
/// A clip of the window, or of its arm and charts, as the window paints them: frame k is
/// the first frame painted once the simulation has run k/fps seconds since the clip began,
/// so a second of clip is a second of simulated time whatever the speed, and a pause
/// (nothing moves) adds nothing. Written by ClipEncoder, with a record beside it
/// (clip.gif.json for clip.gif: io::recordPathFor).

#include <QObject>
#include <QString>

#include "export/ClipEncoder.h"

class QWidget;

namespace sa::ui {

class FigureScene;

class ClipRecorder : public QObject {
    Q_OBJECT
  public:
    /// What the clip shows.
    enum class Area { Window, View };  ///< the whole window; the arm and the charts
    /// Frames per second of WebM and MP4: the window's frame timer (MainWindow::kFrameMs)
    /// draws at most 62.5 per second.
    static constexpr int kVideoRate = 60;

    /// A widget whose property of this name is true is left out of the frames, its place
    /// filled with its parent's background: the recording's own indicator.
    static constexpr const char* kNotFilmed = "notFilmed";

    /// Films scene (a child of its widget).
    explicit ClipRecorder(FigureScene& scene);
    ~ClipRecorder() override;

    /// Why the record of a clip at path could not be written beside it, or an empty
    /// string ("its record's name would be 256 bytes, more than the 255 ..."): known
    /// before the clip is recorded, not only at stop().
    static QString recordProblem(const QString& path);

    /// Starts recording into path (.webm, .mp4 or .gif); false and *error.
    bool start(const QString& path, Area area, QString* error);
    /// Writes the frames still due, then the file and its record; false and *error.
    bool stop(QString* error);
    /// Drops the clip (nothing is left behind).
    void abandon();

    [[nodiscard]] bool recording() const { return encoder_.isOpen(); }
    [[nodiscard]] long frames() const { return encoder_.frames(); }
    /// Simulated time recorded so far, s.
    [[nodiscard]] double seconds() const { return clipTime_; }
    [[nodiscard]] int fps() const { return encoder_.fps(); }
    [[nodiscard]] const QString& path() const { return encoder_.path(); }

  signals:
    /// After frames were added.
    void progressed(long frames, double seconds);
    /// Recording stopped on a write error (disk full, …); the clip is dropped.
    void failed(const QString& message);

  protected:
    bool eventFilter(QObject* watched, QEvent* e) override;

  private:
    void take(double simTime);
    void addOrFail();
    bool addDue(long due, QString* error);
    /// The area as the window last painted it, or rendered anew (see start()).
    QImage capture();
    /// Fills the place of each shown kNotFilmed widget within the area in frame.
    void blankUnfilmed(QImage& frame) const;
    void paintNow();
    [[nodiscard]] QWidget& area() const;

    FigureScene& scene_;
    ClipEncoder encoder_;
    Area area_ = Area::Window;
    bool fromPaint_ = false;  ///< frames from the window's backing store, taken as it paints
    bool painting_ = false;
    double lastTime_ = 0.0, clipTime_ = 0.0, startTime_ = 0.0;
};

}  // namespace sa::ui
