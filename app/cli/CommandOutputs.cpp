#include "cli/CommandOutputs.h"

#include <QDir>
#include <QFileInfo>

#include "cli/CommandLine.h"
#include "io/AtomicFile.h"
#include "run/ExitCodes.h"
#include "run/Interrupt.h"

namespace sa::cli {

CommandOutputs::CommandOutputs(QString source, QString dir, bool keepPartial)
    : source_(std::move(source)), dir_(std::move(dir)), keepPartial_(keepPartial) {}

void CommandOutputs::watchInterrupts() const {
    installInterruptHandlers();
}

const StopToken& CommandOutputs::stop() const {
    return interruptToken();
}

bool CommandOutputs::makeDirectory(QString* error) {
    for (QString d = QDir::cleanPath(QDir(dir_).absolutePath()); !QFileInfo::exists(d);
         d = QFileInfo(d).path())
        made_ << d;
    return io::makeDirectory(dir_, error);
}

void CommandOutputs::workDone(int signal) {
    holdInterrupts();
    signal_ = signal;
}

void CommandOutputs::workDone() {
    workDone(stop().reason());
}

QString CommandOutputs::partialName(const QString& name) {
    const qsizetype dot = name.lastIndexOf('.');
    return dot < 0 ? name + QStringLiteral(".partial")
                   : name.left(dot) + QStringLiteral(".partial") + name.mid(dot);
}

QString CommandOutputs::name(const QString& name) const {
    return partial() ? partialName(name) : name;
}

QString CommandOutputs::path(const QString& name) const {
    return QDir(dir_).filePath(this->name(name));
}

bool CommandOutputs::stage(const QString& name, const QByteArray& bytes, QString* error) {
    return files_.stage(path(name), bytes, error);
}

bool CommandOutputs::commit() {
    QString error;
    if (files_.commit(&error)) return true;
    printError(error);
    return false;
}

void CommandOutputs::abandon() const {
    for (const QString& d : made_) QDir().rmdir(d);  // only if empty, deepest first
}

int CommandOutputs::nothingWritten(const QString& what, const QString& hint) const {
    abandon();
    printError(QStringLiteral("%1: %2; nothing written%3").arg(source_, what, hint));
    return interruptedExitCode(signal_);
}

int CommandOutputs::wrotePartial(const QString& what, const QString& wrote) const {
    printError(QStringLiteral("%1: %2; %3").arg(source_, what, wrote));
    return interruptedExitCode(signal_);
}

int CommandOutputs::failed(const QString& error) const {
    printError(error);
    return kExitFailure;
}

QString CommandOutputs::interruption() const {
    return QStringLiteral("interrupted by ") + QString::fromUtf8(signalName(signal_));
}

}  // namespace sa::cli
