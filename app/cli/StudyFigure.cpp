// front.svg and front.png of `slidingarm study`: every law's points of steady RMS against
// chattering on logarithmic axes, its front joined by a line, the common front marked.
#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "cli/StudyFiles.h"
#include "plot/Palette.h"

namespace sa::cli {

namespace {

constexpr double kW = 820, kH = 520, kLeft = 80, kRight = 170, kTop = 50, kBottom = 60;

std::string f1(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

std::string tick(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

/// A logarithmic axis from the 1-2-5 step below lo to the one above hi.
struct LogAxis {
    double d0 = 0, d1 = 1;  ///< log10 of the ends
    LogAxis(double lo, double hi) {
        if (!(lo > 0 && hi >= lo)) lo = 1e-3, hi = 1.0;
        d0 = std::log10(step(lo, false));
        d1 = std::log10(step(hi, true));
        if (d1 <= d0) d1 = d0 + std::log10(2.0);
    }
    /// The 1, 2 or 5 × 10^k at or below v (above when up).
    static double step(double v, bool up) {
        const double decade = std::pow(10.0, std::floor(std::log10(v)));
        double best = up ? 10 * decade : decade;
        for (const double m : {1.0, 2.0, 5.0, 10.0}) {
            const double c = m * decade;
            if (up && c >= v * (1 - 1e-12)) return c;
            if (!up && c <= v * (1 + 1e-12)) best = c;
        }
        return best;
    }
    [[nodiscard]] double unit(double v) const { return (std::log10(v) - d0) / (d1 - d0); }
    [[nodiscard]] bool holds(double v) const {
        const double l = std::log10(v);
        return l >= d0 - 1e-9 && l <= d1 + 1e-9;
    }
};

std::string objectiveLabel(TuneObjective o) {
    switch (o) {
        case TuneObjective::SteadyRms:
            return "Steady RMS error";
        case TuneObjective::Rms:
            return "RMS error";
        case TuneObjective::Iae:
            return "IAE";
        case TuneObjective::Itae:
            return "ITAE";
    }
    return "Objective";
}

std::string objectiveUnit(TuneObjective o) {
    return o == TuneObjective::Iae ? "rad·s" : o == TuneObjective::Itae ? "rad·s²" : "rad";
}

}  // namespace

QByteArray frontSvg(const StudySummary& s, const StudyInputs& in) {
    using namespace ui::colour;
    constexpr std::array<QRgb, 8> colours{kBlue,   kRed,   kGreen, kPurple,
                                          kOrange, kBrown, kPink,  kCyan};
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    for (const FrontPoint& p : s.fronts)
        if (std::isfinite(p.chattering) && std::isfinite(p.tracking) && p.chattering > 0 &&
            p.tracking > 0) {
            xlo = std::min(xlo, p.chattering), xhi = std::max(xhi, p.chattering);
            ylo = std::min(ylo, p.tracking), yhi = std::max(yhi, p.tracking);
        }
    const LogAxis ax(xlo, xhi), ay(ylo, yhi);
    const auto x = [&](double v) { return kLeft + (kW - kLeft - kRight) * ax.unit(v); };
    const auto y = [&](double v) { return kH - kBottom - (kH - kTop - kBottom) * ay.unit(v); };
    std::string out =
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"820\" height=\"520\" "
        "viewBox=\"0 0 820 520\" font-family=\"sans-serif\" font-size=\"12\">\n"
        "<title>Tracking against chattering: " +
        in.spec.toStdString() +
        "</title>\n<rect width=\"820\" height=\"520\" fill=\"white\"/>\n"
        "<text x=\"80\" y=\"28\" font-size=\"14\">" +
        objectiveLabel(in.settings.objective) +
        " against chattering on validation, one point per chattering limit</text>\n";
    const auto grid = [&](const LogAxis& a, bool vertical) {
        for (double d = std::floor(a.d0 + 1e-9); d <= a.d1; ++d)
            for (const int m : {1, 2, 5}) {
                const double v = m * std::pow(10.0, d);
                if (!a.holds(v)) continue;
                const std::string c = m == 1 ? "#bbb" : "#ddd";
                if (vertical) {
                    const std::string xx = f1(x(v));
                    out += "<line x1=\"" + xx + "\" x2=\"" + xx + "\" y1=\"" + f1(kTop) +
                           "\" y2=\"" + f1(kH - kBottom) + "\" stroke=\"" + c + "\"/>\n";
                    out += "<text x=\"" + xx + "\" y=\"" + f1(kH - kBottom + 16) +
                           "\" text-anchor=\"middle\">" + tick(v) + "</text>\n";
                } else {
                    const std::string yy = f1(y(v));
                    out += "<line x1=\"" + f1(kLeft) + "\" x2=\"" + f1(kW - kRight) + "\" y1=\"" +
                           yy + "\" y2=\"" + yy + "\" stroke=\"" + c + "\"/>\n";
                    out += "<text x=\"" + f1(kLeft - 6) + "\" y=\"" + f1(y(v) + 4) +
                           "\" text-anchor=\"end\">" + tick(v) + "</text>\n";
                }
            }
    };
    grid(ax, true);
    grid(ay, false);
    out += "<text x=\"" + f1((kLeft + kW - kRight) / 2) + "\" y=\"" + f1(kH - 18) +
           "\" text-anchor=\"middle\">chattering of the applied torque, worse joint (N·m/s)"
           "</text>\n<text transform=\"translate(20 " +
           f1((kTop + kH - kBottom) / 2) + ") rotate(-90)\" text-anchor=\"middle\">" +
           objectiveLabel(in.settings.objective) + " (" + objectiveUnit(in.settings.objective) +
           ")</text>\n";
    for (std::size_t li = 0; li < s.laws.size(); ++li) {
        const ControllerKind k = s.laws[li].law;
        const std::string colour = hex(colours[li % colours.size()]).toStdString();
        std::vector<std::pair<double, double>> path;  // the law's front, in rising x
        for (const bool front : {false, true})
            for (const FrontPoint& p : s.fronts) {
                if (p.law != k || p.onFront != front || !(p.chattering > 0 && p.tracking > 0))
                    continue;
                const std::string cx = f1(x(p.chattering)), cy = f1(y(p.tracking));
                if (p.onFront) path.emplace_back(x(p.chattering), y(p.tracking));
                out += "<circle cx=\"" + cx + "\" cy=\"" + cy + "\" r=\"" +
                       (p.onCommonFront ? "6" : "4") + "\" stroke=\"" + colour + "\" fill=\"" +
                       (p.onFront ? colour : std::string("white")) + "\" stroke-width=\"1.5\"/>\n";
            }
        std::sort(path.begin(), path.end());
        std::string line;
        for (const auto& [px, py] : path)
            line.append(line.empty() ? "" : " ").append(f1(px)).append(",").append(f1(py));
        if (!line.empty())
            out += "<polyline points=\"" + line + "\" fill=\"none\" stroke=\"" + colour +
                   "\" stroke-width=\"1.5\"/>\n";
        const std::string ly = f1(kTop + 10 + 20.0 * static_cast<double>(li));
        out += "<circle cx=\"" + f1(kW - kRight + 20) + "\" cy=\"" + ly + "\" r=\"4\" fill=\"" +
               colour + "\"/>\n<text x=\"" + f1(kW - kRight + 30) + "\" y=\"" +
               f1(kTop + 14 + 20.0 * static_cast<double>(li)) + "\">" + std::string(toString(k)) +
               "</text>\n";
    }
    const std::string ny = f1(kTop + 20.0 + 20.0 * static_cast<double>(s.laws.size()));
    out += "<text x=\"" + f1(kW - kRight + 14) + "\" y=\"" + ny +
           "\" font-size=\"10\">filled: on its front</text>\n<text x=\"" + f1(kW - kRight + 14) +
           "\" y=\"" + f1(kTop + 34.0 + 20.0 * static_cast<double>(s.laws.size())) +
           "\" font-size=\"10\">large: on the common front</text>\n</svg>\n";
    return QByteArray::fromStdString(out);
}

std::optional<QByteArray> frontPng(const QByteArray& svg, QString* error) {
    QSvgRenderer renderer(svg);
    if (!renderer.isValid()) {
        *error = QStringLiteral("front.png: the figure's SVG does not render");
        return std::nullopt;
    }
    QImage image(static_cast<int>(2 * kW), static_cast<int>(2 * kH), QImage::Format_RGB32);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        renderer.render(&painter);
    }
    image.setDotsPerMeterX(7559);  // 192 dpi: the SVG's size on paper
    image.setDotsPerMeterY(7559);
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG")) {
        *error = QStringLiteral("front.png: cannot encode the image");
        return std::nullopt;
    }
    return bytes;
}

}  // namespace sa::cli
