// Placeholders until the window lands (issue 4).
#include <cstdio>

#include "GuiMain.h"
#include "PlotExport.h"

namespace sa::ui {

int guiMain(int, char**) {
    std::fprintf(stderr, "slidingarm: the window is not built yet; see `slidingarm --help`\n");
    return 1;
}

bool writePlots(const std::vector<Sample>&, const QString&, QString* error) {
    if (error) *error = "plot export is not built yet";
    return false;
}

}  // namespace sa::ui
