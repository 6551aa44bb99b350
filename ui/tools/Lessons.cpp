#include "tools/Lessons.h"

#include <QObject>

#include "io/ScenarioIo.h"

namespace sa::ui {

namespace {

Lesson chattering() {
    Lesson l;
    l.key = "chattering";
    l.title = QObject::tr("Chattering: sat against sign");
    l.preset = ":paper-sine";
    l.timeWindow = 2.0;
    l.runs = {[](Scenario&) {},
              [](Scenario& s) { s.control.controller.switching = SwitchingKind::Sign; }};
    l.text = QObject::tr(
        "<h3>Chattering: sat against sign</h3>"
        "<p>Two runs of the type-2 fuzzy NFTSMC on the paper's sine reference: the first "
        "switches with a boundary layer (sat, φ = 0.01 rad), the second with the sign "
        "function of the textbook law.</p>"
        "<p><b>Look at</b> the torque chart: the sign run's torque jumps between two values "
        "at every control step, the sat run's is smooth. In the Runs table the chattering "
        "index (the mean |dτ/dt|) of the sign run is hundreds of times larger, while its "
        "late error (max |e| after the transient) is smaller: sign holds the state on S = 0, "
        "at the price of a torque no motor follows.</p>"
        "<p><b>Then change</b> the control rate of the sign run to 200 Hz (Loop, then "
        "Reset): the same law at a slower rate leaves the surface further between steps; "
        "its late error grows several times and its torque chatters at 200 Hz.</p>");
    return l;
}

Lesson boundaryLayer() {
    Lesson l;
    l.key = "boundary-layer";
    l.title = QObject::tr("The boundary layer's width against the late error");
    l.preset = ":paper-sine";
    l.timeWindow = 10.0;
    for (double phi : {0.001, 0.01, 0.1})
        l.runs.push_back([phi](Scenario& s) { s.control.controller.boundaryLayer = phi; });
    l.text = QObject::tr(
        "<h3>The boundary layer's width against the late error</h3>"
        "<p>Three runs with the sat switching function and a boundary layer φ of 0.001, "
        "0.01 and 0.1 rad. Inside the layer the switching term is linear in S, so the state "
        "is only driven into the layer, not onto S = 0.</p>"
        "<p><b>Look at</b> the S chart, where the band ±φ is outlined, and at the late "
        "error in the Runs table: it grows with φ (at φ = 0.1 it is about half of φ), while "
        "the chattering index falls. The width is the trade between tracking and a smooth "
        "torque.</p>"
        "<p><b>Then change</b> φ of the selected run with its slider while it runs: a mark "
        "on every chart says when, and the error follows within a second.</p>");
    return l;
}

Lesson fuzzyModel() {
    Lesson l;
    l.key = "fuzzy-model";
    l.title = QObject::tr("What the fuzzy model costs: nftsmc against nftsmc-t2");
    l.preset = ":paper-sine";
    l.timeWindow = 10.0;
    l.runs = {[](Scenario& s) { s.control.controller.kind = ControllerKind::Nftsmc; },
              [](Scenario&) {}};
    l.text = QObject::tr(
        "<h3>What the fuzzy model costs</h3>"
        "<p>The same NFTSMC twice: the first computes its equivalent control from the exact "
        "model of the arm, the second from the interval type-2 fuzzy model built from local "
        "linear models (the paper's law). Both face the same 10 % uncertainty and "
        "disturbance.</p>"
        "<p><b>Look at</b> the type-2 fuzzy model's view (right): the footprint of each "
        "input's sets, the rules firing now and the model's error against the exact one. "
        "That error is an uncertainty the switching term must absorb: in the Runs table the "
        "fuzzy run's error on joint 2 is larger than the exact-model run's.</p>"
        "<p><b>Then change</b> the number of fuzzy sets or their footprint (the fuzzy "
        "model's section of the settings) and watch the model's error and the run's error "
        "move together.</p>");
    return l;
}

Lesson robustness() {
    Lesson l;
    l.key = "robustness";
    l.title = QObject::tr("Robustness to uncertainty, and where it ends");
    l.preset = ":paper-sine";
    l.timeWindow = 10.0;
    for (double u : {-30.0, 0.0, 30.0})
        l.runs.push_back([u](Scenario& s) { s.uncertainty.percent = u; });
    l.runs.push_back([](Scenario& s) {
        s.uncertainty.percent = -30.0;
        s.control.controller.kind = ControllerKind::Smc;
    });
    l.text = QObject::tr(
        "<h3>Robustness to uncertainty, and where it ends</h3>"
        "<p>The type-2 fuzzy NFTSMC on arms 30 % lighter, exact and 30 % heavier than its "
        "model, and a linear SMC on the lighter arm. A sliding mode is robust only to the "
        "uncertainty its switching gain bounds: the a₀, a₁, a₂ of eq. (8) were chosen for "
        "the paper's 10 %.</p>"
        "<p><b>Look at</b> the error chart: at −30 % the NFTSMC loses its sliding mode and "
        "its late error is tens of times that of the other runs, while the SMC, which runs on "
        "the exact nominal model, still tracks.</p>"
        "<p><b>Then change</b> a₀ of the −30 % NFTSMC run from 2 to 6 with its slider: the "
        "bound covers the uncertainty again, and the error comes back within seconds. A "
        "sweep shows the whole map: Simulation, then Robustness map.</p>");
    return l;
}

Lesson finiteTime() {
    Lesson l;
    l.key = "finite-time";
    l.title = QObject::tr("Finite-time reaching: the NFTSMC surface against a line");
    l.preset = ":paper-sine";
    l.timeWindow = 3.0;
    const auto start = [](Scenario& s) {
        s.initial.q1 = 1.2;  // a large initial error: the reaching phase shows
        s.initial.q2 = -0.5;
        s.control.controller.switching = SwitchingKind::Sign;
    };
    l.runs = {[start](Scenario& s) {
                  start(s);
                  s.control.controller.kind = ControllerKind::Nftsmc;
              },
              [start](Scenario& s) {
                  start(s);
                  s.control.controller.kind = ControllerKind::Smc;
              }};
    l.text = QObject::tr(
        "<h3>Finite-time reaching</h3>"
        "<p>The NFTSMC and a linear SMC from a large initial error (1 rad on joint 1), both "
        "with the sign function so that each slides exactly on its own surface.</p>"
        "<p><b>Look at</b> the phase plane: the dashed curve is the selected run's surface "
        "S = 0. The SMC's is the line ė = −λe, on which the error only decays "
        "exponentially; the NFTSMC's curve of eq. (9) is steep near the origin, so on it "
        "the error reaches zero in finite time. Select each run in the Runs panel to see "
        "its surface. In the Runs table the NFTSMC's late error is a few times smaller "
        "than the SMC's. Finite time is about the end of the approach, not its start: the "
        "SMC, with a larger peak torque, gets near the reference sooner.</p>"
        "<p><b>Then change</b> β (between 1 and 2) or k₂ of the NFTSMC surface and watch "
        "how the curve bends near the origin.</p>");
    return l;
}

}  // namespace

const std::vector<Lesson>& lessons() {
    static const std::vector<Lesson> all{chattering(), boundaryLayer(), fuzzyModel(), robustness(),
                                         finiteTime()};
    return all;
}

const Lesson* findLesson(const QString& key) {
    for (const Lesson& l : lessons())
        if (l.key == key) return &l;
    return nullptr;
}

std::vector<Scenario> lessonScenarios(const Lesson& lesson) {
    const Scenario base = io::loadScenario(lesson.preset).scenario;
    std::vector<Scenario> out;
    for (const auto& change : lesson.runs) {
        Scenario s = base;
        change(s);
        out.push_back(s);
    }
    return out;
}

}  // namespace sa::ui
