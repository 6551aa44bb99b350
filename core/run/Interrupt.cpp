#include "run/Interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <thread>

namespace sa {

namespace {
// Written by the handler, read by the loops given the token: lock-free atomics are
// async-signal-safe, a mutex would not be. Constant-initialized: nothing to construct
// when a signal comes first.
constinit StopToken gInterrupt;
std::atomic<bool> gHolding{false};
std::atomic<int> gNoted{0};  // signals that came while holding
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free);

// The temporary files a signal removes before it ends the process. A slot's path is written
// only by the thread that claimed the slot (free -> claimed) and read only by the handler
// that took it (armed -> claimed), never by both at once; the handler runs on any thread.
enum SlotState : int { kFree, kClaimed, kArmed };
constexpr std::size_t kPathMax = 4096;
struct Temporary {
    std::atomic<int> state{kFree};
    char path[kPathMax];
};
Temporary gTemporaries[16];

extern "C" void onInterrupt(int signal) {
    if (gHolding.load()) {
        gNoted.fetch_add(1);  // the write goes on, whole
        return;
    }
    if (gInterrupt.request(signal)) return;  // the loops stop at their next step
    // A later one: the run has not stopped. End now, as the default action would, but
    // without leaving the temporary files behind (unlink is async-signal-safe).
    for (Temporary& t : gTemporaries) {
        int armed = kArmed;
        if (t.state.compare_exchange_strong(armed, kClaimed)) ::unlink(t.path);
    }
    struct sigaction byDefault {};
    byDefault.sa_handler = SIG_DFL;
    sigemptyset(&byDefault.sa_mask);
    ::sigaction(signal, &byDefault, nullptr);
    ::raise(signal);  // blocked until the handler returns, then the default action ends us
}
}  // namespace

void installInterruptHandlers() {
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    sigaddset(&action.sa_mask, SIGINT);
    sigaddset(&action.sa_mask, SIGTERM);
    action.sa_flags = SA_RESTART;  // as signal(2) installs it: reads and writes go on
    ::sigaction(SIGINT, &action, nullptr);
    ::sigaction(SIGTERM, &action, nullptr);
}

void holdInterrupts() {
    gHolding.store(true);
}

const StopToken& interruptToken() {
    return gInterrupt;
}

int rememberTemporary(const char* path) {
    const std::size_t n = std::strlen(path);
    if (n >= kPathMax) return -1;
    for (int i = 0; i < static_cast<int>(std::size(gTemporaries)); ++i) {
        Temporary& t = gTemporaries[i];
        int free = kFree;
        if (!t.state.compare_exchange_strong(free, kClaimed)) continue;
        std::memcpy(t.path, path, n + 1);
        t.state.store(kArmed);  // the handler sees the whole path, or none
        return i;
    }
    return -1;
}

void forgetTemporary(int token) {
    if (token < 0 || token >= static_cast<int>(std::size(gTemporaries))) return;
    // Fails only when the handler took the slot: the process is ending.
    int armed = kArmed;
    gTemporaries[token].state.compare_exchange_strong(armed, kFree);
}

void writePauseForTest() {
    const char* seconds = std::getenv("SLIDINGARM_TEST_WRITE_PAUSE");
    if (seconds == nullptr) return;
    const int noted = gNoted.load();
    std::fputs("slidingarm: test hook: the write waits for a signal\n", stderr);
    std::fflush(stderr);
    const auto end = std::chrono::steady_clock::now() +
                     std::chrono::milliseconds(static_cast<long>(1000 * std::atof(seconds)));
    while (gNoted.load() == noted && std::chrono::steady_clock::now() < end)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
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
