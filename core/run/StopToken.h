#pragma once
/// @file StopToken.h
/// A request to stop the long loops of the core (a run, the runs of a set, a sweep, a
/// tuning) at their next step. The caller holds the token and sets it: the window's
/// Cancel, or the signal handler of the headless commands (run/Interrupt.h); the loops
/// only read it.

#include <atomic>

namespace sa {

/// Set once, read from any thread. Lock-free, so a signal handler may set it.
class StopToken {
  public:
    /// The reason a caller gives that is not a signal: the window's Cancel.
    static constexpr int kCancelled = -1;

    constexpr StopToken() = default;
    StopToken(const StopToken&) = delete;
    StopToken& operator=(const StopToken&) = delete;

    /// Asks the loops to stop for `reason` (a signal number, or kCancelled). True when
    /// this was the first request: the first reason stays.
    bool request(int reason = kCancelled) noexcept {
        int none = 0;
        return reason_.compare_exchange_strong(none, reason);
    }
    [[nodiscard]] bool requested() const noexcept { return reason() != 0; }
    /// The reason of the first request, or 0.
    [[nodiscard]] int reason() const noexcept { return reason_.load(std::memory_order_relaxed); }

    /// A token nobody sets: for a loop that runs to its end.
    [[nodiscard]] static const StopToken& none() noexcept;

  private:
    std::atomic<int> reason_{0};
    static_assert(std::atomic<int>::is_always_lock_free);
};

}  // namespace sa
