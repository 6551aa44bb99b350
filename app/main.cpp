// slidingarm: dispatches to the window or to a headless subcommand (app/cli/).
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "cli/Commands.h"
#include "io/OptionText.h"
#include "run/ExitCodes.h"
#include "window/GuiMain.h"

int main(int argc, char** argv) {
    if (const std::string bad = sa::io::nonUtf8Argument(argc, argv); !bad.empty()) {
        std::fprintf(stderr, "slidingarm: %s\n", bad.c_str());
        return sa::kExitBadInput;
    }
    const std::string_view command = argc > 1 ? argv[1] : "gui";
    if (command == "gui") {
        // The window gets [program, arguments after "gui"] and makes its own QApplication.
        std::vector<char*> guiArgv{argv[0]};
        for (int i = 2; i < argc; ++i) guiArgv.push_back(argv[i]);
        guiArgv.push_back(nullptr);
        return sa::ui::guiMain(static_cast<int>(guiArgv.size()) - 1, guiArgv.data());
    }
    const auto app = sa::cli::makeApplication(argc, argv);
    QStringList args = QCoreApplication::arguments();
    args.removeAt(1);  // [program, options...] for the subcommand's parser
    if (command == "run") return sa::cli::runCommand(args);
    if (command == "compare") return sa::cli::compareCommand(args);
    if (command == "sweep") return sa::cli::sweepCommand(args);
    if (command == "tune") return sa::cli::tuneCommand(args);
    if (command == "study") return sa::cli::studyCommand(args);
    if (command == "presets") return sa::cli::presetsCommand(args);
    if (command == "schema") return sa::cli::schemaCommand(args);
    if (command == "bench") return sa::cli::benchCommand(args);
    if (command == "--help" || command == "-h" || command == "help") {
        sa::cli::printUsage(false);
        return sa::kExitOk;
    }
    if (command == "--version") {
        std::printf("slidingarm %s\n", SLIDINGARM_VERSION);
        return sa::kExitOk;
    }
    sa::cli::printUsage(true);
    return sa::kExitBadInput;
}
