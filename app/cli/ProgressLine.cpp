#include "cli/ProgressLine.h"

#include <unistd.h>

#include <cstdarg>
#include <cstdio>

namespace sa::cli {

ProgressLine::ProgressLine(const QCommandLineParser& p)
    : show_(::isatty(STDERR_FILENO) && !p.isSet(QStringLiteral("quiet"))) {}

void ProgressLine::update(bool last, const char* format, ...) {
    if (!show_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!last && now - shown_ < std::chrono::milliseconds(100)) return;
    shown_ = now;
    std::fputc('\r', stderr);
    va_list args;
    va_start(args, format);
    std::vfprintf(stderr, format, args);
    va_end(args);
    std::fputs("   ", stderr);
    std::fflush(stderr);
}

void ProgressLine::end() {
    if (show_) std::fputs("\n", stderr);
}

double ProgressLine::seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace sa::cli
