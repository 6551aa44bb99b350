// `slidingarm schema`: the JSON Schema of scenario files, from the parameter tables.
#include <QCommandLineParser>

#include <cstdio>

#include "cli/CommandLine.h"
#include "cli/Commands.h"
#include "io/ScenarioSchema.h"
#include "run/ExitCodes.h"

namespace sa::cli {

int schemaCommand(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Prints the JSON Schema (draft 2020-12) of scenario files, generated from the "
        "parameter tables; resources/scenario.schema.json is its output."));
    if (const auto code = parseOrExit(p, args, "schema")) return *code;
    if (!p.positionalArguments().isEmpty()) {
        printError(QStringLiteral("schema: takes no arguments"));
        return kExitBadInput;
    }
    const QByteArray schema = io::scenarioSchema();
    std::fwrite(schema.constData(), 1, static_cast<std::size_t>(schema.size()), stdout);
    return kExitOk;
}

}  // namespace sa::cli
