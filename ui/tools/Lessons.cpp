#include "tools/Lessons.h"

#include <QObject>

#include "io/ScenarioIo.h"

namespace sa::ui {

namespace {

Lesson chattering() {
    Lesson l;
    l.chart = ChartPanel::Torques;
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
    l.chart = ChartPanel::Sliding;
    l.selected = 2;  // the widest layer: its band ±φ is the one shaded on the S chart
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
        "<p><b>Look at</b> the S chart, where the selected run's band ±φ (φ = 0.1 rad) is "
        "shaded in its colour, and at the late "
        "error in the Runs table: it grows with φ (at φ = 0.1 it is about half of φ), while "
        "the chattering index falls. The width is the trade between tracking and a smooth "
        "torque.</p>"
        "<p><b>Then change</b> φ of the selected run with its slider while it runs: a mark "
        "on every chart says when, and the error follows within a second.</p>");
    return l;
}

Lesson fuzzyModel() {
    Lesson l;
    l.selected = 1;  // the type-2 fuzzy model's view shows for this run
    l.chart = ChartPanel::Errors;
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
        "<p><b>Look at</b> the Type-2 fuzzy model view (beside the charts, or its tab on a "
        "small screen): the footprint of each "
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
    l.chart = ChartPanel::Errors;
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
    l.chart = ChartPanel::Phase;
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
        "<p>The NFTSMC and a linear SMC from a large initial error (1.2 rad on joint 1), both "
        "with the sign function so that each slides exactly on its own surface.</p>"
        "<p><b>Look at</b> the phase plane: the grey dashed curve is the selected run's "
        "surface S = 0. The SMC's is the line ė = −λe, on which the error only decays "
        "exponentially; the NFTSMC's curve of eq. (9) is steep near the origin, so on it "
        "the error reaches zero in finite time. Select each run in the Runs panel to see "
        "its surface. In the Runs table the NFTSMC's late error is a few times smaller "
        "than the SMC's. Finite time is about the end of the approach, not its start: the "
        "SMC, with a larger peak torque, gets near the reference sooner.</p>"
        "<p><b>Then change</b> β (between 1 and 2) or k₂ of the NFTSMC surface and watch "
        "how the curve bends near the origin.</p>");
    return l;
}

Lesson noise() {
    Lesson l;
    l.chart = ChartPanel::Sliding;
    l.key = "noise";
    l.title = QObject::tr("Noise and the terminal surface");
    l.preset = ":paper-sine";
    l.timeWindow = 5.0;
    const auto noisy = [](Scenario& s) {
        s.sensor.noise = 1.0e-3;  // rad on each measured angle
        s.sensor.velocity = VelocitySource::Difference;
    };
    l.runs = {[](Scenario& s) { s.control.controller.kind = ControllerKind::Nftsmc; },
              [noisy](Scenario& s) {
                  noisy(s);
                  s.control.controller.kind = ControllerKind::Nftsmc;
              },
              [noisy](Scenario& s) {
                  noisy(s);
                  s.control.controller.kind = ControllerKind::Smc;
              }};
    l.text = QObject::tr(
        "<h3>Noise and the terminal surface</h3>"
        "<p>The NFTSMC (on the exact model, so that only its surface differs) with an ideal "
        "sensor, then the NFTSMC and a linear SMC whose encoders add 1 mrad of noise and "
        "whose rates are the difference of two noisy angles. At 1 kHz that difference turns "
        "1 mrad into about 1.4 rad/s of noise on ė, a hundred times the true rate while the "
        "arm tracks.</p>"
        "<p><b>Look at</b> the S chart and the torques: S is now mostly noise, far outside "
        "the boundary layer, so both laws switch at random and the chattering index in the "
        "Runs table is thousands of times the ideal run's. Without noise the NFTSMC "
        "tracks within 15 % of what the SMC would; with noise its late error is more than "
        "twice the SMC's. Its "
        "surface weighs ė by k₂|ė|^β, and Ṡ acts on ë through βk₂|ė|^(β−1), which vanishes "
        "as ė → 0: the equivalent control of eq. (12) divides by it, so it takes ė to the "
        "power 2 − β and follows each noisy rate as a large, changing torque. The linear "
        "surface passes the noise on only in proportion.</p>"
        "<p><b>Then change</b> the velocity of the noisy NFTSMC run from difference to "
        "filtered (Sensor, cut-off 50 Hz, then Reset): its late error falls more than "
        "five times and its chattering about three times. Rates for a terminal surface "
        "want a filter, or an observer.</p>");
    return l;
}

Lesson actuatorLag() {
    Lesson l;
    l.chart = ChartPanel::Torques;
    l.key = "actuator-lag";
    l.title = QObject::tr("Actuator lag and chattering");
    l.preset = ":paper-sine";
    l.timeWindow = 2.0;
    const auto law = [](Scenario& s, SwitchingKind switching, double lag) {
        s.control.controller.kind = ControllerKind::Nftsmc;
        s.control.controller.switching = switching;
        s.actuator.timeConstant = lag;  // s, first-order drive
    };
    l.runs = {[law](Scenario& s) { law(s, SwitchingKind::Sign, 0.0); },
              [law](Scenario& s) { law(s, SwitchingKind::Sign, 0.03); },
              [law](Scenario& s) { law(s, SwitchingKind::Saturation, 0.0); },
              [law](Scenario& s) { law(s, SwitchingKind::Saturation, 0.03); }};
    l.text = QObject::tr(
        "<h3>Actuator lag and chattering</h3>"
        "<p>The NFTSMC with the sign function and with sat (φ = 0.01 rad), each once with "
        "an ideal drive and once with a drive that follows its command with a 30 ms "
        "first-order lag, as a current loop or a hydraulic valve does.</p>"
        "<p><b>Look at</b> the torque chart: it draws the command, which with sign still "
        "jumps at every step. The Runs table's chattering index is that of the torque that "
        "reaches the arm, and the lag smooths it to a fiftieth. The price is in the late "
        "error: the switching now acts 30 ms late, the state no longer stays on S = 0 but "
        "circles it, and the sign run's late error grows more than five times. The sat "
        "runs hardly notice the lag (within half again): their torque was smooth "
        "already, and their boundary layer costs more than the lag.</p>"
        "<p><b>Then change</b> the lag of the second run (Actuator, time constant) to "
        "50 ms: its late error grows again, about three times. A lag turns the ideal "
        "sliding mode into a real one, whose size the lag sets.</p>");
    return l;
}

}  // namespace

const std::vector<Lesson>& lessons() {
    static const std::vector<Lesson> all{chattering(), boundaryLayer(), fuzzyModel(), robustness(),
                                         finiteTime(), noise(),         actuatorLag()};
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
