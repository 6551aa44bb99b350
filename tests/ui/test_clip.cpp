// Clips of the window, read back with FFmpeg's own demuxers and decoders: the frames
// decoded and the time they span are what the simulation ran, at the clip's rate; a
// refused --record leaves nothing behind, and an unfinished clip neither.
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "RunProgram.h"
#include "WindowTest.h"
#include "control/ControllerRegistry.h"
#include "export/ClipEncoder.h"
#include "export/ClipRecorder.h"
#include "export/FigureActions.h"
#include "window/MainWindow.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

using namespace sa;
using ui::ClipRecorder;
using ui::MainWindow;

namespace {

// What a clip file holds, as FFmpeg reads it.
struct ClipInfo {
    bool ok = false;
    QString codec;
    int width = 0, height = 0;
    long packets = 0, frames = 0;  ///< demuxed, and decoded
    double end = 0.0;              ///< the last frame's end, s
    QString comment;               ///< the container's "comment" tag
    QImage lastLuma;               ///< the last frame's Y plane (4:2:0 clips)
    QImage lastRgb;                ///< the last frame in RGB (a GIF's)
};

ClipInfo readClip(const QString& path) {
    ClipInfo out;
    AVFormatContext* f = nullptr;
    if (avformat_open_input(&f, QFile::encodeName(path).constData(), nullptr, nullptr) < 0)
        return out;
    const AVCodec* decoder = nullptr;
    const int s = avformat_find_stream_info(f, nullptr) < 0
                      ? -1
                      : av_find_best_stream(f, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
    AVCodecContext* c = s >= 0 ? avcodec_alloc_context3(decoder) : nullptr;
    if (c && avcodec_parameters_to_context(c, f->streams[s]->codecpar) >= 0 &&
        avcodec_open2(c, decoder, nullptr) >= 0) {
        const AVRational tb = f->streams[s]->time_base;
        out.codec = QString::fromUtf8(decoder->name);
        out.width = c->width;
        out.height = c->height;
        if (const AVDictionaryEntry* e = av_dict_get(f->metadata, "comment", nullptr, 0))
            out.comment = QString::fromUtf8(e->value);
        AVPacket* p = av_packet_alloc();
        AVFrame* frame = av_frame_alloc();
        auto drain = [&] {
            while (avcodec_receive_frame(c, frame) >= 0) {
                ++out.frames;
                if (frame->format != AV_PIX_FMT_YUV420P) {
                    out.lastRgb = QImage(frame->width, frame->height, QImage::Format_RGB32);
                    SwsContext* to = sws_getContext(
                        frame->width, frame->height, AVPixelFormat(frame->format), frame->width,
                        frame->height, AV_PIX_FMT_BGRA, SWS_POINT, nullptr, nullptr, nullptr);
                    uint8_t* dst[] = {out.lastRgb.bits()};
                    const int stride[] = {int(out.lastRgb.bytesPerLine())};
                    sws_scale(to, frame->data, frame->linesize, 0, frame->height, dst, stride);
                    sws_freeContext(to);
                    continue;
                }
                out.lastLuma = QImage(frame->width, frame->height, QImage::Format_Grayscale8);
                for (int y = 0; y < frame->height; ++y)
                    std::memcpy(out.lastLuma.scanLine(y), frame->data[0] + y * frame->linesize[0],
                                std::size_t(frame->width));
            }
        };
        while (av_read_frame(f, p) >= 0) {
            if (p->stream_index == s) {
                ++out.packets;
                // A frame lasts its packet's duration, or one frame of the stream's rate.
                const AVRational rate = f->streams[s]->avg_frame_rate;
                const double last =
                    p->duration > 0 ? p->duration * av_q2d(tb) : av_q2d(av_inv_q(rate));
                out.end = std::max(out.end, p->pts * av_q2d(tb) + last);
                avcodec_send_packet(c, p);
                drain();
            }
            av_packet_unref(p);
        }
        avcodec_send_packet(c, nullptr);
        drain();
        out.ok = true;
        av_frame_free(&frame);
        av_packet_free(&p);
    }
    avcodec_free_context(&c);
    avformat_close_input(&f);
    return out;
}

using test::quickScenario;

// The largest difference between a clip's luma and an image's (BT.601, limited range, as
// FFmpeg converts it), over blocks of 16 × 16 pixels: a block's mean averages out the
// codec's loss at edges, while a moved arm or a changed label moves whole blocks.
double blockLumaDifference(const QImage& luma, const QImage& image) {
    constexpr int kBlock = 16;
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    double worst = 0.0;
    for (int by = 0; by + kBlock <= luma.height(); by += kBlock)
        for (int bx = 0; bx + kBlock <= luma.width(); bx += kBlock) {
            double sum = 0.0;
            for (int y = by; y < by + kBlock; ++y) {
                const auto* in = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
                for (int x = bx; x < bx + kBlock; ++x) {
                    const QRgb p = in[x];
                    const double y601 =
                        16.0 + (65.481 * qRed(p) + 128.553 * qGreen(p) + 24.966 * qBlue(p)) / 255.0;
                    sum += luma.constScanLine(y)[x] - y601;
                }
            }
            worst = std::max(worst, std::abs(sum) / (kBlock * kBlock));
        }
    return worst;
}

// Runs the window as fast as it goes until sim time t, where it pauses by itself.
using test::runTo;

// Every entry of dir, hidden temporary files too.
QStringList entries(const QString& dir) {
    return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot);
}

// The window at 1000×700 and shown (a clip records it as it paints), quickScenario()
// loaded and paused.
void showPaused(MainWindow& w) {
    w.setSpeed(0.0);
    w.resize(1000, 700);
    w.show();
    w.useScenario(quickScenario());
    QTest::qWait(100);
}

}  // namespace

class TestClip : public QObject {
    Q_OBJECT
  private slots:
    // One second of simulated time at each kind's rate, with a pause in the middle that
    // adds nothing; the record beside the clip says what made it.
    void eachKindHoldsTheFramesOfTheTimeRun_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("codec");
        QTest::addColumn<int>("rate");
        QTest::newRow("webm") << "clip.webm" << ui::ClipEncoder::encoderName(ui::ClipKind::WebM)
                              << ClipRecorder::kVideoRate;
        QTest::newRow("mp4") << "clip.mp4"
                             << "h264" << ClipRecorder::kVideoRate;
        QTest::newRow("gif") << "clip.gif"
                             << "gif" << ui::ClipEncoder::kGifRate;
    }
    void eachKindHoldsTheFramesOfTheTimeRun() {
        QFETCH(QString, file);
        QFETCH(QString, codec);
        QFETCH(int, rate);
        QTemporaryDir dir;
        MainWindow w(false);
        showPaused(w);
        ClipRecorder clip(w);
        QString error;
        const QString path = dir.filePath(file);
        QVERIFY2(clip.start(path, ClipRecorder::Area::Window, &error), qPrintable(error));
        QCOMPARE(clip.fps(), rate);
        runTo(w, 0.5);
        QTest::qWait(200);  // paused: nothing moves, nothing is added
        const QImage atHalf = w.grab().toImage();
        const long atPause = clip.frames();
        QCOMPARE(atPause, long(std::ceil(0.5 * rate)));  // the frames that start before 0.5 s
        runTo(w, 1.0);
        QVERIFY(!QFile::exists(path));  // written under a hidden name until the end
        QVERIFY2(clip.stop(&error), qPrintable(error));
        QCOMPARE(clip.frames(), long(rate));

        const ClipInfo info = readClip(path);
        QVERIFY(info.ok);
        // libvpx's decoder is "libvpx-vp9" or FFmpeg's own "vp9": either names the codec.
        QVERIFY2(info.codec.contains(codec.section('-', -1)) || codec.contains(info.codec),
                 qPrintable(info.codec + " for " + codec));
        QCOMPARE(info.packets, long(rate));
        QCOMPARE(info.frames, long(rate));
        QVERIFY2(std::abs(info.end - 1.0) < 0.5 / rate, qPrintable(QString::number(info.end)));
        const QSize area = w.size();
        if (file.endsWith(".gif")) {
            QVERIFY(info.width <= ui::ClipEncoder::kGifMaxWidth);
            // On its palette, the last frame against the window scaled as the clip was.
            const QImage now = w.grab().toImage().scaled(
                info.width, info.height, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
            QImage luma(info.width, info.height, QImage::Format_Grayscale8);
            for (int y = 0; y < luma.height(); ++y)
                for (int x = 0; x < luma.width(); ++x) {
                    const QRgb p = info.lastRgb.pixel(x, y);
                    luma.scanLine(y)[x] = uchar(std::lround(
                        16.0 + (65.481 * qRed(p) + 128.553 * qGreen(p) + 24.966 * qBlue(p)) / 255));
                }
            const double off = blockLumaDifference(luma, now);
            qInfo("largest block luma difference %.2f", off);
            QVERIFY2(off < 15.0, qPrintable(QString::number(off)));
        } else {
            QCOMPARE(info.width, area.width() & ~1);
            QCOMPARE(info.height, area.height() & ~1);
            // The last frame is the window as it stands (paused at the end), within the
            // codec's loss; the window at 0.5 s, or a blank one, is far from it.
            const QImage now = w.grab().toImage();
            QImage blank(now.size(), QImage::Format_RGB32);
            blank.fill(w.palette().window().color());
            const double off = blockLumaDifference(info.lastLuma, now);
            const double staleOff = blockLumaDifference(info.lastLuma, atHalf);
            const double blankOff = blockLumaDifference(info.lastLuma, blank);
            qInfo("largest block luma difference %.2f (the window at 0.5 s %.2f, blank %.2f)", off,
                  staleOff, blankOff);
            // Measured: 6.5 (VP9) and 7.2 (H.264) against 58 and 103.
            QVERIFY2(off < 15.0 && staleOff > 30.0 && blankOff > 30.0,
                     qPrintable(QString::number(off)));
        }
        // What made it, beside the clip: the law and the time span.
        const QJsonObject record =
            QJsonDocument::fromJson(readAll(QDir(dir.path()).filePath(file + ".json"))).object();
        QCOMPARE(record["what"].toString(), "clip");
        QCOMPARE(record["files"].toArray().first().toString(), file);
        QCOMPARE(record["runs"].toArray().first()["controller"].toString(), "nftsmc");
        QCOMPARE(record["timeRange"].toArray().at(1).toDouble(), w.simTime());
        if (!file.endsWith(".gif"))  // a GIF has no tags
            QCOMPARE(QJsonDocument::fromJson(info.comment.toUtf8())["what"].toString(), "clip");
        QStringList written{file + ".json", file};
        written.sort();
        QCOMPARE(entries(dir.path()), written);
    }

    // The arm and the charts alone: the central widget's size (a hidden window: each frame
    // rendered anew).
    void theViewAreaIsTheArmAndCharts() {
        QTemporaryDir dir;
        MainWindow w(false);
        w.setSpeed(0.0);
        w.resize(1200, 800);
        w.useScenario(quickScenario());
        // A clip keeps the size its area had at the start: show the window and let its
        // layout settle first (a hidden window lays out only when grabbed, and on a busy
        // machine queued resizes come late).
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QSize settled;
        QTRY_VERIFY([&] {
            QTest::qWait(50);
            const QSize now = w.centralWidget()->size();
            return std::exchange(settled, now) == now;
        }());
        ClipRecorder clip(w);
        QString error;
        QVERIFY2(clip.start(dir.filePath("v.webm"), ClipRecorder::Area::View, &error),
                 qPrintable(error));
        runTo(w, 0.1);
        QVERIFY2(clip.stop(&error), qPrintable(error));
        const ClipInfo info = readClip(dir.filePath("v.webm"));
        QCOMPARE(info.width, settled.width() & ~1);
        QCOMPARE(info.height, settled.height() & ~1);
        QCOMPARE(w.centralWidget()->size(), settled);
        QCOMPARE(info.frames, 6L);
    }

    // The recording's own indicator, a red "● REC 0.3 s, 18 frames" in the status bar, is
    // seen in the window and not in its frames: the clip's status bar holds no red.
    void theIndicatorIsNotFilmed() {
        QTemporaryDir dir;
        MainWindow w(false);
        showPaused(w);
        auto* figures = w.findChild<ui::FigureActions*>();
        auto* indicator = w.findChild<QLabel*>("recordingIndicator");
        QVERIFY(figures && indicator);
        QString error;
        const QString path = dir.filePath("r.gif");  // in RGB: red is told from black
        QVERIFY2(figures->recorder().start(path, ClipRecorder::Area::Window, &error),
                 qPrintable(error));
        runTo(w, 0.3);
        QTest::qWait(100);
        runTo(w, 0.6);
        QVERIFY(indicator->isVisible());
        QVERIFY2(indicator->text().contains("REC"), qPrintable(indicator->text()));
        const QRect bar(w.statusBar()->mapTo(&w, QPoint(0, 0)), w.statusBar()->size());
        const QSize window = w.size();
        QVERIFY2(figures->recorder().stop(&error), qPrintable(error));
        const ClipInfo info = readClip(path);
        QVERIFY(info.ok);
        const double ky = info.height / double(window.height());
        int red = 0;
        for (int y = int(bar.top() * ky); y < std::min(info.height, int(bar.bottom() * ky)); ++y)
            for (int x = 0; x < info.width; ++x) {
                const QRgb p = info.lastRgb.pixel(x, y);
                red += qRed(p) > 150 && qGreen(p) < 110 && qBlue(p) < 110 ? 1 : 0;
            }
        QVERIFY2(red == 0, qPrintable(QString("%1 red pixels in the clip's status bar").arg(red)));
    }

    // A clip dropped before its end leaves no file, not even the temporary one.
    void anAbandonedClipLeavesNothing() {
        QTemporaryDir dir;
        MainWindow w(false);
        w.setSpeed(0.0);
        w.useScenario(quickScenario());
        QTest::qWait(100);
        {
            ClipRecorder clip(w);
            QString error;
            QVERIFY2(clip.start(dir.filePath("c.mp4"), ClipRecorder::Area::Window, &error),
                     qPrintable(error));
            runTo(w, 0.2);
            QVERIFY(clip.frames() > 0);
            QCOMPARE(entries(dir.path()).size(), 1);  // the hidden temporary file
            clip.abandon();
        }
        QCOMPARE(entries(dir.path()), QStringList());
    }

    // `gui --record` as a user runs it, offscreen.
    void theCommandLineRecords() {
        QTemporaryDir dir;
        const QString path = dir.filePath("run.webm");
        const Result r =
            slidingarm({"gui", "--fresh", "--scenario", ":paper-sine", "--speed", "0", "--run-for",
                        "0.5", "--record", path, "--record-area", "view", "--quit"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("30 frames at 60 per second, 0.500 s"), qPrintable(r.out));
        const ClipInfo info = readClip(path);
        QCOMPARE(info.frames, 30L);
        QVERIFY(std::abs(info.end - 0.5) < 0.5 / 60);
        QCOMPARE(entries(dir.path()), (QStringList{"run.webm", "run.webm.json"}));
    }

    // A refused --record: exit 2, one line naming the option, nothing written.
    void aBadRecordPathIsRefused_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("why");
        QTest::newRow("suffix") << "clip.avi"
                                << "must end in .webm, .mp4 or .gif";
        QTest::newRow("folder") << "missing/clip.webm"
                                << "does not exist";
        QTest::newRow("a folder") << "taken.webm"
                                  << "is a folder";
    }
    void aBadRecordPathIsRefused() {
        QFETCH(QString, name);
        QFETCH(QString, why);
        QTemporaryDir dir;
        QDir(dir.path()).mkdir("taken.webm");
        const QString path = dir.filePath(name);
        const Result r = slidingarm(
            {"gui", "--fresh", "--run-for", "0.2", "--speed", "0", "--record", path, "--quit"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("--record = " + path + ": ") && r.err.contains(why),
                 qPrintable(r.err));
        QCOMPARE(entries(dir.path()), QStringList{"taken.webm"});
        QCOMPARE(entries(dir.filePath("taken.webm")), QStringList());
    }
};

QTEST_MAIN(TestClip)
#include "test_clip.moc"
