#pragma once
/// @file ClipEncoder.h
/// A clip file written frame by frame through FFmpeg's libraries: WebM (VP9, or VP8),
/// MP4 (H.264) or an animated GIF (libavcodec's gif encoder on a 6×6×6 colour cube and 35 greys).
/// The file is written under a hidden temporary name and takes its own only at finish(). Frames are
/// converted and encoded on a thread of the encoder's own, a few frames behind add(), which waits
/// rather than drops a frame when that thread falls behind.

#include <QByteArray>
#include <QImage>
#include <QSize>
#include <QString>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

namespace sa::ui {

/// The kinds of clip, by the file's suffix.
enum class ClipKind { WebM, Mp4, Gif };

class ClipEncoder {
  public:
    /// Frames per second of a GIF: its delays are in hundredths of a second.
    static constexpr int kGifRate = 25;
    /// Widest GIF frame, px: a GIF is for slides, and its size grows with the area.
    static constexpr int kGifMaxWidth = 960;

    ClipEncoder();
    ~ClipEncoder();  ///< a clip not finished leaves nothing behind
    ClipEncoder(const ClipEncoder&) = delete;
    ClipEncoder& operator=(const ClipEncoder&) = delete;

    /// The kind for path's suffix (.webm, .mp4, .gif), or why there is none ("must end in
    /// .webm, .mp4 or .gif", "no H.264 encoder in this FFmpeg").
    static bool kindFor(const QString& path, ClipKind* kind, QString* why);
    /// The encoder's name for kind in this FFmpeg, e.g. "libvpx-vp9"; empty for none.
    static QString encoderName(ClipKind kind);

    /// Starts a clip of frames of `size` (rounded down to even sides; a GIF's is scaled to
    /// at most kGifMaxWidth) at `fps` (a GIF's is kGifRate), with `title` and `comment` in
    /// the file's metadata. False and *error ("path: why").
    bool open(const QString& path, QSize size, int fps, const QString& title,
              const QByteArray& comment, QString* error);
    /// Frames add() queues before it waits for the encoding thread.
    static constexpr std::size_t kQueued = 6;

    /// Appends one frame, scaled to the clip's size if it differs; false and *error when
    /// an earlier frame failed to encode or write.
    bool add(const QImage& frame, QString* error);
    /// Flushes the encoder, writes the trailer, syncs, and gives the file its name, with
    /// `beside` (a second file, e.g. the clip's record) when given: both or neither.
    bool finish(QString* error, const QString& besidePath = {}, const QByteArray& beside = {});
    /// Drops the clip: its temporary file is removed.
    void abandon();

    [[nodiscard]] bool isOpen() const;
    [[nodiscard]] long frames() const { return frames_; }
    [[nodiscard]] int fps() const { return fps_; }
    [[nodiscard]] QSize size() const { return size_; }
    [[nodiscard]] const QString& path() const { return path_; }

  private:
    struct Av;
    void encodeLoop();
    bool encode(const QImage& frame, QString* error);
    bool send(bool flush, QString* error);
    void stopThread();
    std::unique_ptr<Av> av_;
    // The queue between add() and the encoding thread, under mutex_.
    std::thread thread_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<QImage> queue_;
    bool closing_ = false;
    QString threadError_;  ///< the first failure of the encoding thread
    QString path_, temporary_;
    QSize size_;
    int fps_ = 0;
    long frames_ = 0;
    ClipKind kind_ = ClipKind::WebM;
};

}  // namespace sa::ui
