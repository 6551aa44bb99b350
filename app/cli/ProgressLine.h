#pragma once
/// @file ProgressLine.h
/// The progress line of a long command (sweep, tune) on the terminal: rewritten in place,
/// at most every 100 ms, and only when stderr is a terminal and --quiet is not given.

#include <QCommandLineParser>

#include <chrono>

namespace sa::cli {

class ProgressLine {
  public:
    /// Shown when stderr is a terminal and p has no --quiet.
    explicit ProgressLine(const QCommandLineParser& p);
    /// Rewrites the line, printf-style; unless `last`, not sooner than 100 ms after the
    /// last time.
    [[gnu::format(printf, 3, 4)]] void update(bool last, const char* format, ...);
    /// Ends the line, when one was shown.
    void end();
    /// Seconds since the line was made: the command's wall time.
    [[nodiscard]] double seconds() const;

  private:
    bool show_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point shown_{};
};

}  // namespace sa::cli
