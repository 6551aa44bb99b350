#pragma once
/// @file Interrupt.h
/// SIGINT and SIGTERM during a headless run (run, compare, sweep, bench, tune): the run stops
/// at its next control step and the command decides what to write (nothing, or
/// --keep-partial). Once it writes, further signals wait for the write to finish.

#include "run/StopToken.h"

namespace sa {

/// Installs handlers for SIGINT and SIGTERM. The first signal only sets interruptToken()
/// (the loops given it stop at their next step). A later one, before holdInterrupts(), ends the
/// process at once by the default action, should a run not react, after removing the temporary
/// files named with rememberTemporary(): it leaves no hidden file behind.
void installInterruptHandlers();

/// From here on the command writes (or discards) its result: every further SIGINT or
/// SIGTERM is only noted, so the files take their names whole, or are removed, and no
/// temporary file is left behind. interruptToken() keeps the signal that stopped the run.
void holdInterrupts();

/// The token the signal handlers set, with the signal as its reason: the headless
/// commands hand it to the loops they run.
[[nodiscard]] const StopToken& interruptToken();

/// Names a hidden temporary file the process is writing, for the handler to remove should a
/// signal end the process. Returns a token for forgetTemporary(), or -1 when the path is too
/// long or every slot is taken (the file would then be left behind).
int rememberTemporary(const char* path);

/// The file was renamed into place or removed: no longer the handler's to remove.
void forgetTemporary(int token);

/// Test hook, so that a test can send a signal while a result is being written: with
/// SLIDINGARM_TEST_WRITE_PAUSE=S in the environment, says "test hook: the write waits" on
/// stderr and waits up to S seconds for a signal. io::StagedFiles::commit() calls it, its
/// files staged under their temporary names.
void writePauseForTest();

/// "SIGINT", "SIGTERM" or "signal N".
[[nodiscard]] const char* signalName(int signal);

/// The conventional exit code of a process ended by `signal`: 128 + signal.
[[nodiscard]] inline int interruptedExitCode(int signal) {
    return 128 + signal;
}

}  // namespace sa
