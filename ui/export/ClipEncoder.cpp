#include "export/ClipEncoder.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <algorithm>
#include <array>
#include <cerrno>

#include "io/StagedFiles.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace sa::ui {

namespace {

QString avError(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return QString::fromUtf8(text);
}

const AVCodec* encoderFor(ClipKind kind) {
    switch (kind) {
        case ClipKind::WebM:
            if (const AVCodec* c = avcodec_find_encoder(AV_CODEC_ID_VP9)) return c;
            return avcodec_find_encoder(AV_CODEC_ID_VP8);
        case ClipKind::Mp4:
            return avcodec_find_encoder(AV_CODEC_ID_H264);
        case ClipKind::Gif:
            return avcodec_find_encoder(AV_CODEC_ID_GIF);
    }
    return nullptr;
}

const char* muxerFor(ClipKind kind) {
    return kind == ClipKind::WebM ? "webm" : kind == ClipKind::Mp4 ? "mp4" : "gif";
}

// A GIF's palette: a 6 × 6 × 6 colour cube (0 to 215), then 35 greys between the cube's
// six (216 to 250), which the window's light panels and the text's antialiasing need. No
// colour appears twice: libavcodec's gif encoder merges equal entries and then mapped
// white to black.
constexpr int kCube = 216, kGreySteps = 40, kPalette = 256;

const std::array<QRgb, kPalette>& palette() {
    static const std::array<QRgb, kPalette> colours = [] {
        std::array<QRgb, kPalette> c{};
        for (int i = 0; i < kCube; ++i) c[i] = qRgb(i / 36 * 51, i / 6 % 6 * 51, i % 6 * 51);
        int n = kCube;
        for (int k = 1; k < kGreySteps; ++k)
            if (k % 8 != 0) {  // k = 8, 16, … are the cube's own greys
                const int v = k * 255 / kGreySteps;
                c[n++] = qRgb(v, v, v);
            }
        return c;
    }();
    return colours;
}

// The palette index of each grey level: the nearest of the cube's and the extra greys.
const std::array<uint8_t, 256>& greyIndex() {
    static const std::array<uint8_t, 256> lut = [] {
        std::array<uint8_t, 256> out{};
        for (int v = 0; v < 256; ++v) {
            int best = 0, bestOff = 256;
            for (int i = 0; i < kPalette; ++i) {
                const QRgb c = palette()[i];
                if (qRed(c) != qGreen(c) || qGreen(c) != qBlue(c) || (i >= kCube && c == 0))
                    continue;
                if (std::abs(qRed(c) - v) < bestOff) best = i, bestOff = std::abs(qRed(c) - v);
            }
            out[v] = uint8_t(best);
        }
        return out;
    }();
    return lut;
}

// The palette index of an RGB pixel: a grey for a pixel within a few steps of grey, else
// the nearest of six levels per channel.
inline uint8_t paletteIndex(QRgb p) {
    const int r = qRed(p), g = qGreen(p), b = qBlue(p);
    if (std::max({r, g, b}) - std::min({r, g, b}) < 12) return greyIndex()[(r + g + b + 1) / 3];
    auto level = [](int v) { return (v * 5 + 127) / 255; };
    return uint8_t(level(r) * 36 + level(g) * 6 + level(b));
}

}  // namespace

struct ClipEncoder::Av {
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    AVStream* stream = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* scale = nullptr;
    int64_t pts = 0;  ///< the next frame's, in frames
    ~Av() {
        sws_freeContext(scale);
        av_packet_free(&packet);
        av_frame_free(&frame);
        avcodec_free_context(&codec);
        if (format && format->pb) avio_closep(&format->pb);
        avformat_free_context(format);
    }
};

ClipEncoder::ClipEncoder() = default;

ClipEncoder::~ClipEncoder() {
    abandon();
}

bool ClipEncoder::isOpen() const {
    return av_ != nullptr;
}

QString ClipEncoder::encoderName(ClipKind kind) {
    const AVCodec* c = encoderFor(kind);
    return c ? QString::fromUtf8(c->name) : QString();
}

bool ClipEncoder::kindFor(const QString& path, ClipKind* kind, QString* why) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == "webm")
        *kind = ClipKind::WebM;
    else if (suffix == "mp4")
        *kind = ClipKind::Mp4;
    else if (suffix == "gif")
        *kind = ClipKind::Gif;
    else {
        *why = QStringLiteral("must end in .webm, .mp4 or .gif");
        return false;
    }
    if (!encoderFor(*kind)) {
        *why = *kind == ClipKind::WebM  ? QStringLiteral("this FFmpeg has no VP9 or VP8 encoder")
               : *kind == ClipKind::Mp4 ? QStringLiteral("this FFmpeg has no H.264 encoder")
                                        : QStringLiteral("this FFmpeg has no GIF encoder");
        return false;
    }
    return true;
}

bool ClipEncoder::open(const QString& path, QSize size, int fps, const QString& title,
                       const QByteArray& comment, QString* error) {
    abandon();
    auto fail = [&](const QString& why) {
        if (error) *error = path + ": " + why;
        abandon();
        return false;
    };
    QString why;
    if (!kindFor(path, &kind_, &why)) return fail(why);
    if (kind_ == ClipKind::Gif) {
        fps = kGifRate;
        if (size.width() > kGifMaxWidth)
            size = QSize(kGifMaxWidth, size.height() * kGifMaxWidth / size.width());
    }
    size = QSize(size.width() & ~1, size.height() & ~1);  // 4:2:0 wants even sides
    if (size.width() < 2 || size.height() < 2) return fail(QStringLiteral("nothing to record"));
    const QFileInfo info(path);
    if (!info.absoluteDir().exists())
        return fail(QStringLiteral("the folder %1 does not exist").arg(info.absolutePath()));
    QByteArray name = QFile::encodeName(io::temporaryTemplate(info.absoluteFilePath()));
    const int fd = ::mkstemp(name.data());
    if (fd < 0) return fail(io::systemError(errno));
    ::fchmod(fd, 0644);
    ::close(fd);
    path_ = info.absoluteFilePath();
    temporary_ = QFile::decodeName(name);
    size_ = size;
    fps_ = fps;
    frames_ = 0;

    av_log_set_level(AV_LOG_ERROR);  // the encoders' banners are not the window's to print
    av_ = std::make_unique<Av>();
    Av& a = *av_;
    const AVCodec* codec = encoderFor(kind_);
    int rc = avformat_alloc_output_context2(&a.format, nullptr, muxerFor(kind_), name.constData());
    if (rc < 0 || !a.format) return fail(avError(rc));
    a.codec = avcodec_alloc_context3(codec);
    a.codec->width = size.width();
    a.codec->height = size.height();
    a.codec->time_base = AVRational{1, fps};
    a.codec->framerate = AVRational{fps, 1};
    a.codec->pix_fmt = kind_ == ClipKind::Gif ? AV_PIX_FMT_PAL8 : AV_PIX_FMT_YUV420P;
    a.codec->gop_size = 2 * fps;  // a key frame every 2 s: players can seek
    a.codec->thread_count = 2;
    if (a.format->oformat->flags & AVFMT_GLOBALHEADER)
        a.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    AVDictionary* options = nullptr;
    const QByteArray encoder = codec->name;
    if (encoder == "libvpx-vp9") {
        // Constant quality, fast enough to follow the window on a small machine.
        av_dict_set(&options, "deadline", "realtime", 0);
        av_dict_set(&options, "cpu-used", "8", 0);
        av_dict_set(&options, "row-mt", "1", 0);
        av_dict_set(&options, "crf", "32", 0);
        a.codec->bit_rate = 0;
    } else if (encoder == "libvpx") {
        av_dict_set(&options, "deadline", "realtime", 0);
        av_dict_set(&options, "cpu-used", "8", 0);
        a.codec->bit_rate = 4'000'000;
    } else if (encoder == "libx264") {
        av_dict_set(&options, "preset", "veryfast", 0);
        av_dict_set(&options, "crf", "23", 0);
    }
    rc = avcodec_open2(a.codec, codec, &options);
    av_dict_free(&options);
    if (rc < 0) return fail(QStringLiteral("%1: %2").arg(codec->name, avError(rc)));
    a.stream = avformat_new_stream(a.format, nullptr);
    avcodec_parameters_from_context(a.stream->codecpar, a.codec);
    a.stream->time_base = a.codec->time_base;
    if (!title.isEmpty()) av_dict_set(&a.format->metadata, "title", title.toUtf8().constData(), 0);
    if (!comment.isEmpty()) av_dict_set(&a.format->metadata, "comment", comment.constData(), 0);
    rc = avio_open(&a.format->pb, ("file:" + name).constData(), AVIO_FLAG_WRITE);
    if (rc < 0) return fail(avError(rc));
    rc = avformat_write_header(a.format, nullptr);
    if (rc < 0) return fail(avError(rc));
    a.frame = av_frame_alloc();
    a.frame->format = a.codec->pix_fmt;
    a.frame->width = size.width();
    a.frame->height = size.height();
    a.packet = av_packet_alloc();
    if (av_frame_get_buffer(a.frame, 0) < 0) return fail(QStringLiteral("out of memory"));
    closing_ = false;
    threadError_.clear();
    queue_.clear();
    thread_ = std::thread([this] { encodeLoop(); });
    return true;
}

bool ClipEncoder::add(const QImage& image, QString* error) {
    if (!av_) return false;
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return queue_.size() < kQueued || !threadError_.isEmpty(); });
    if (!threadError_.isEmpty()) {
        if (error) *error = threadError_;
        return false;
    }
    queue_.push_back(image);  // implicitly shared: the thread reads its own copy
    ++frames_;
    changed_.notify_all();
    return true;
}

void ClipEncoder::encodeLoop() {
    for (;;) {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return !queue_.empty() || closing_; });
        if (queue_.empty()) return;  // closing, and every frame encoded
        const QImage frame = std::move(queue_.front());
        queue_.pop_front();
        changed_.notify_all();  // room for the next
        lock.unlock();
        QString error;
        if (!encode(frame, &error)) {
            lock.lock();
            threadError_ = error;
            queue_.clear();
            changed_.notify_all();
            return;
        }
    }
}

void ClipEncoder::stopThread() {
    if (!thread_.joinable()) return;
    {
        const std::lock_guard lock(mutex_);
        closing_ = true;
    }
    changed_.notify_all();
    thread_.join();
}

// On the encoding thread: one frame converted, encoded and written.
bool ClipEncoder::encode(const QImage& image, QString* error) {
    Av& a = *av_;
    if (av_frame_make_writable(a.frame) < 0) {
        if (error) *error = path_ + ": out of memory";
        return false;
    }
    if (kind_ == ClipKind::Gif) {
        const QImage rgb = (image.size() == size_ ? image
                                                  : image.scaled(size_, Qt::IgnoreAspectRatio,
                                                                 Qt::SmoothTransformation))
                               .convertToFormat(QImage::Format_RGB32);
        for (int y = 0; y < size_.height(); ++y) {
            const auto* in = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
            uint8_t* out = a.frame->data[0] + y * a.frame->linesize[0];
            for (int x = 0; x < size_.width(); ++x) out[x] = paletteIndex(in[x]);
        }
        // PAL8's palette: 256 native-endian 0xAARRGGBB words, as QRgb is.
        auto* colours = reinterpret_cast<uint32_t*>(a.frame->data[1]);
        std::copy(palette().begin(), palette().end(), colours);
    } else {
        const QImage rgb = image.convertToFormat(QImage::Format_RGBX8888);
        a.scale = sws_getCachedContext(a.scale, rgb.width(), rgb.height(), AV_PIX_FMT_RGB0,
                                       size_.width(), size_.height(), AV_PIX_FMT_YUV420P,
                                       SWS_BICUBIC, nullptr, nullptr, nullptr);
        const uint8_t* src[] = {rgb.constBits()};
        const int stride[] = {int(rgb.bytesPerLine())};
        sws_scale(a.scale, src, stride, 0, rgb.height(), a.frame->data, a.frame->linesize);
    }
    a.frame->pts = a.pts++;
    return send(false, error);
}

bool ClipEncoder::send(bool flush, QString* error) {
    Av& a = *av_;
    int rc = avcodec_send_frame(a.codec, flush ? nullptr : a.frame);
    while (rc >= 0) {
        rc = avcodec_receive_packet(a.codec, a.packet);
        if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return true;
        if (rc < 0) break;
        av_packet_rescale_ts(a.packet, a.codec->time_base, a.stream->time_base);
        a.packet->stream_index = a.stream->index;
        rc = av_interleaved_write_frame(a.format, a.packet);
    }
    if (error) *error = path_ + ": " + avError(rc);
    return false;
}

bool ClipEncoder::finish(QString* error, const QString& besidePath, const QByteArray& beside) {
    if (!av_) return false;
    Av& a = *av_;
    auto fail = [&](const QString& why) {
        if (error && !why.isEmpty()) *error = path_ + ": " + why;
        abandon();
        return false;
    };
    stopThread();  // every frame queued is encoded first
    if (!threadError_.isEmpty()) {
        if (error) *error = threadError_;
        return fail({});
    }
    if (!send(true, error)) return fail({});
    int rc = av_write_trailer(a.format);
    if (rc < 0) return fail(avError(rc));
    rc = avio_closep(&a.format->pb);
    if (rc < 0) return fail(avError(rc));
    av_.reset();
    // The data reaches the disk before the name does (io/StagedFiles.h).
    const QByteArray name = QFile::encodeName(temporary_);
    const int fd = ::open(name.constData(), O_RDONLY);
    if (fd < 0 || ::fsync(fd) != 0) {
        const int err = errno;
        if (fd >= 0) ::close(fd);
        return fail(io::systemError(err));
    }
    ::close(fd);
    io::StagedFiles files;
    files.adopt(temporary_, path_);
    temporary_.clear();  // the staged files own it now
    return (besidePath.isEmpty() || files.stage(besidePath, beside, error)) && files.commit(error);
}

void ClipEncoder::abandon() {
    {
        const std::lock_guard lock(mutex_);
        queue_.clear();  // not worth encoding
    }
    stopThread();
    av_.reset();
    if (!temporary_.isEmpty()) QFile::remove(temporary_);
    temporary_.clear();
}

}  // namespace sa::ui
