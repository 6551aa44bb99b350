// `slidingarm presets`: the scenarios embedded in the binary.
#include <QCommandLineParser>

#include <cstdio>

#include "cli/CommandLine.h"
#include "cli/Commands.h"
#include "io/ScenarioIo.h"
#include "run/ExitCodes.h"

namespace sa::cli {

int presetsCommand(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Lists the shipped scenarios; run one with slidingarm run :NAME. Their files are in "
        "resources/scenarios/ of the source tree."));
    if (const auto code = parseOrExit(p, args, "presets")) return *code;
    if (!p.positionalArguments().isEmpty()) {
        printError(QStringLiteral("presets: takes no arguments"));
        return kExitBadInput;
    }
    for (const io::PresetInfo& preset : io::presets())
        std::printf(":%-14s %s\n", qPrintable(preset.name), qPrintable(preset.description));
    return kExitOk;
}

}  // namespace sa::cli
