#pragma once
// What the tests of the window share: Qt's test paths, a quick scenario, and running the
// window's runs to a time. For tests that link the window's library.
#include <QByteArray>
#include <QDir>
#include <QStandardPaths>
#include <QTest>

#include "control/ControllerRegistry.h"
#include "sim/Scenario.h"
#include "window/MainWindow.h"
#include "worker/SimulationWorker.h"

namespace sa::test {

// Qt's test-mode paths, so no test reads or writes the user's saved settings, and a
// runtime folder for Qt (first thing in initTestCase).
inline void useTestPaths() {
    QStandardPaths::setTestModeEnabled(true);
    qputenv("XDG_RUNTIME_DIR", QDir::tempPath().toUtf8());
}

// The default scenario with nftsmc (the exact model: no fuzzy rules to evaluate) on the
// analytic plant: what the window's tests run when the law does not matter.
inline Scenario quickScenario() {
    Scenario s;
    s.control.controller.kind = ControllerKind::Nftsmc;
    s.plant.kind = PlantKind::Analytic;
    return s;
}

// Runs the window's runs to t as fast as they go and leaves them paused there with
// every batch taken.
inline void runTo(ui::MainWindow& w, double t, int timeoutMs = 60000) {
    w.setSpeed(ui::SimulationWorker::kAsFastAsPossible);
    w.setStopTime(t);
    w.setRunning(true);
    QTRY_VERIFY_WITH_TIMEOUT(!w.worker().running() && w.simTime() >= t - 1e-9, timeoutMs);
    for (int i = 0; i < 10; ++i) QTest::qWait(20);  // the last queued batches
}

}  // namespace sa::test
