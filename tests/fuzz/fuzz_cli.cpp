// libFuzzer target of the command line: the bytes are an argument vector (split at
// newlines) handed to the parser `slidingarm run` uses, which refuses it with an exit
// code and one message or accepts it; it runs nothing. An exception escaping the
// parser, a crash, a sanitizer report or a hang is a finding.
#include <QCoreApplication>
#include <QStringList>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "cli/Commands.h"
#include "run/ExitCodes.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static int argc = 1;
    static char name[] = "slidingarm";
    static char* argv[] = {name, nullptr};
    static QCoreApplication app(argc, argv);  // for the presets' Qt resources
    QStringList args{QStringLiteral("slidingarm")};
    const QString text =
        QString::fromUtf8(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    for (const QString& a : text.split(u'\n')) args << a;
    sa::cli::RunRequest request;
    try {
        const auto code = sa::cli::parseRun(args, request);
        if (code && *code != sa::kExitOk && *code != sa::kExitBadInput) {
            std::fprintf(stderr, "fuzz_cli: exit code %d from the parser\n", *code);
            std::abort();
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz_cli: exception escaped the parser: %s\n", e.what());
        std::abort();
    }
    return 0;
}
