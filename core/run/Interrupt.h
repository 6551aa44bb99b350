#pragma once
/// @file Interrupt.h
/// SIGINT and SIGTERM during a headless run (run, compare, bench): the run stops at its next
/// control step and the command decides what to write (nothing, or --keep-partial).

namespace sa {

/// Installs handlers for SIGINT and SIGTERM that only record the signal; a
/// second signal of the same kind ends the process at once (the default action).
void installInterruptHandlers();

/// The signal that asked the run to stop, or 0.
[[nodiscard]] int interruptSignal();

/// "SIGINT", "SIGTERM" or "signal N".
[[nodiscard]] const char* signalName(int signal);

/// The conventional exit code of a process ended by `signal`: 128 + signal.
[[nodiscard]] inline int interruptedExitCode(int signal) {
    return 128 + signal;
}

}  // namespace sa
