// libFuzzer target of the scenario reader (app/io/ScenarioIo): any bytes are
// either refused with one ScenarioError line naming the file, or accepted as a
// scenario that writes back to itself and that the core can build and step.
// Anything else (another exception, a crash, a sanitizer report, a hang) is a finding.
#include <QByteArray>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "io/ScenarioIo.h"
#include "sim/Simulation.h"

namespace {

[[noreturn]] void finding(const char* what, std::string_view detail) {
    std::fprintf(stderr, "fuzz_scenario: %s: %.*s\n", what, static_cast<int>(detail.size()),
                 detail.data());
    std::abort();
}

// Longest refusal message we accept: the longest real one lists a section's fields.
constexpr std::size_t kLongestMessage = 1024;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArray json(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    sa::io::ScenarioFile file;
    try {
        file = sa::io::parseScenario(json, QStringLiteral("fuzz.json"));
    } catch (const sa::io::ScenarioError& e) {
        const std::string_view what = e.what();
        if (!what.starts_with("fuzz.json: ")) finding("message does not name the file", what);
        if (what.find('\n') != std::string_view::npos) finding("message is not one line", what);
        if (what.size() > kLongestMessage) finding("message too long", what.substr(0, 200));
        return 0;
    }
    // Accepted: the writer's output reads back to the same bytes (shortest
    // round-trip numbers, every field).
    const QByteArray once = sa::io::scenarioToJson(file.scenario, file.description);
    sa::io::ScenarioFile again;
    try {
        again = sa::io::parseScenario(once, QStringLiteral("written.json"));
    } catch (const sa::io::ScenarioError& e) {
        finding("the written scenario is refused", e.what());
    }
    if (sa::io::scenarioToJson(again.scenario, again.description) != once)
        finding("write, read, write is not a fixed point", once.left(200).toStdString());
    // A scenario the reader accepts is one the core builds and steps without
    // throwing (a few steps: the loop's own guard handles divergence).
    sa::Simulation sim(file.scenario, 0);
    for (int i = 0; i < 3 && !sim.finished() && sim.status() != sa::RunStatus::Diverged; ++i)
        sim.step();
    return 0;
}
