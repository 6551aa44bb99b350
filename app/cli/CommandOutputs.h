#pragma once
/// @file CommandOutputs.h
/// What run, compare, sweep and tune do alike about their result: a SIGINT or SIGTERM
/// stops the work (run/Interrupt.h), and the command then writes nothing, or with
/// --keep-partial what was computed under names marked partial, which neither replace a
/// whole result nor pass for one; the files of one result replace the old ones together
/// (io::StagedFiles); the exit code says which (run/ExitCodes.h). Each command says what
/// it writes; this does the rest.

#include <QByteArray>
#include <QString>
#include <QStringList>

#include "io/StagedFiles.h"
#include "run/StopToken.h"

namespace sa::cli {

class CommandOutputs {
  public:
    /// source names the command's input in its messages; dir is where it writes.
    CommandOutputs(QString source, QString dir, bool keepPartial);

    /// Before the work and its first temporary file: a signal from here on sets stop().
    void watchInterrupts() const;
    /// The token to hand the work's loops: a SIGINT or SIGTERM sets it.
    [[nodiscard]] const StopToken& stop() const;
    /// Makes DIR, noting the folders it makes: a command that writes nothing removes them.
    /// False with *error when it cannot.
    bool makeDirectory(QString* error);
    /// The work is over, stopped by `signal` (0 when it ran to its end): a signal from
    /// here on is only noted, so that the files come out whole.
    void workDone(int signal);
    /// workDone() with the signal that set stop(), if any.
    void workDone();

    /// The signal that stopped the work, or 0.
    [[nodiscard]] int signal() const { return signal_; }
    [[nodiscard]] bool partial() const { return signal_ != 0; }
    /// Interrupted and without --keep-partial: nothing is to be written.
    [[nodiscard]] bool writesNothing() const { return partial() && !keepPartial_; }
    [[nodiscard]] bool keepsPartial() const { return keepPartial_; }
    [[nodiscard]] const QString& dir() const { return dir_; }

    /// name as the result has it: "sweep.csv", or "sweep.partial.csv" for a partial one.
    [[nodiscard]] QString name(const QString& name) const;
    /// DIR/name(name).
    [[nodiscard]] QString path(const QString& name) const;
    /// name as a partial result has it: "tuning.partial.csv", "tuned.partial".
    [[nodiscard]] static QString partialName(const QString& name);

    /// The files of the result, replaced together by commit().
    [[nodiscard]] io::StagedFiles& files() { return files_; }
    /// Stages bytes as DIR/name(name); false with *error when it cannot.
    bool stage(const QString& name, const QByteArray& bytes, QString* error);
    /// Commits the files staged; false after printing why.
    [[nodiscard]] bool commit();

    /// Removes the folders makeDirectory() made, when nothing was written in them.
    void abandon() const;
    /// After an interruption without --keep-partial: removes the folders made, prints
    /// "SOURCE: what; nothing written<hint>" and returns the signal's exit code.
    int nothingWritten(const QString& what, const QString& hint) const;
    /// After a partial result was written: prints "SOURCE: what; wrote" and returns the
    /// signal's exit code.
    int wrotePartial(const QString& what, const QString& wrote) const;
    /// Prints error and returns kExitFailure: the result was not written.
    int failed(const QString& error) const;
    /// "interrupted by SIGINT".
    [[nodiscard]] QString interruption() const;

  private:
    QString source_, dir_;
    bool keepPartial_;
    int signal_ = 0;
    QStringList made_;  ///< the folders makeDirectory() made, deepest first
    io::StagedFiles files_;
};

}  // namespace sa::cli
