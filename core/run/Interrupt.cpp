#include "run/Interrupt.h"

#include <atomic>
#include <csignal>

namespace sa {

namespace {
// Written by the handler, read by every run's loop: a lock-free atomic is
// async-signal-safe, a mutex would not be.
std::atomic<int> gSignal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void onInterrupt(int signal) {
    gSignal.store(signal, std::memory_order_relaxed);
    // The next Ctrl+C ends the process at once, should a run not react.
    std::signal(signal, SIG_DFL);
}
}  // namespace

void installInterruptHandlers() {
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
}

int interruptSignal() {
    return gSignal.load(std::memory_order_relaxed);
}

const char* signalName(int signal) {
    switch (signal) {
        case SIGINT:
            return "SIGINT";
        case SIGTERM:
            return "SIGTERM";
        default:
            return "a signal";
    }
}

}  // namespace sa
