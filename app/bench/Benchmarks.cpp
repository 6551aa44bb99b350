// The measurements of `slidingarm bench`. Every figure is the median (and p10/p90) over
// timed batches of a fixed number of calls after untimed warm-up batches.
#include "bench/Benchmarks.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <stdexcept>

#include "bench/Machine.h"

#include "dynamics/BulletPlant.h"
#include "fuzzy/FuzzyNominalModel.h"
#include "run/ParallelRunner.h"
#include "sim/Reference.h"
#include "sim/Simulation.h"

namespace sa::bench {

namespace {

Plan plan(const Options& o, long batch) {
    return o.quick ? Plan{1, 5, std::max(1L, batch / 4)} : Plan{3, 15, batch};
}

ArmState initialState(const Scenario& s) {
    return {{s.initial.q1, s.initial.q2}, {s.initial.dq1, s.initial.dq2}};
}

// (a) One bare step of the plant's multibody as advance() takes it: the same multibody,
// the same settings (perturbed masses, substeps, integrator), without the torque mapping.
// Beside it, the world's whole stepSimulation, which the Euler step leaves out.
Figure floorStep(const Scenario& s, const Options& o, bool world) {
    BulletPlant plant(perturbed(s.arm, s.uncertainty), s.plant.substeps, s.plant.bulletRK4);
    const double h = 1.0 / s.loop.rate / s.plant.substeps;
    const bool throughWorld = world || s.plant.bulletRK4;  // RK4 steps only through it
    const Timing v = timeBatches(
        plan(o, 10000), [&] { plant.reset(initialState(s)); },
        [&](long) {
            if (throughWorld)
                plant.stepWorld(h);
            else
                plant.stepMultiBody(h);
            return 0.0;
        });
    if (world)
        return {"floor.bullet.world", "btMultiBodyDynamicsWorld::stepSimulation, bare", "ns", v};
    return {"floor.bullet",
            throughWorld ? "btMultiBodyDynamicsWorld::stepSimulation (RK4), bare"
                         : "btMultiBody Euler step as the plant takes it, bare",
            "ns", v};
}

// (b), (c) One Simulation::step: reference, controller, plant, metrics and recording.
// The run is long enough that the recorder (reserved at reset) keeps every sample.
// Without recording (cap 0, as `run` and `compare` use it) the figure shows what the
// recorder's writes into fresh memory cost.
Figure simulationStep(Scenario s, PlantKind kind, const Options& o, long batch, bool record) {
    s.plant.kind = kind;
    const Plan p = plan(o, batch);
    const long steps = static_cast<long>(p.warmup + p.reps) * p.batch;
    s.loop.duration = static_cast<double>(steps + 1) / s.loop.rate;
    Simulation sim(s, record ? static_cast<std::size_t>(steps + 1) : 0);
    const Timing v = timeBatches(
        p, [] {}, [&](long) { return sim.step().tau[0]; });
    const std::string plant(toString(kind));
    return {"step." + plant + (record ? "" : ".norecord"),
            "Simulation::step, " + plant + " plant, " +
                std::string(toString(s.control.controller.kind)) + ", metrics, " +
                (record ? "recording" : "no recording"),
            "ns", v};
}

// Controller inputs along a real closed-loop run (the analytic plant, nftsmc-t2), so
// every law sees realistic errors rather than one repeated state.
struct Input {
    ArmState x;
    ReferenceSample r;
    double t;
};

std::vector<Input> recordInputs(Scenario s, int n) {
    s.plant.kind = PlantKind::Analytic;
    s.loop.duration = static_cast<double>(n) / s.loop.rate;
    Simulation sim(s, static_cast<std::size_t>(n));
    sim.runToEnd();
    const Vec2 start(s.initial.q1, s.initial.q2);
    std::vector<Input> in;
    in.reserve(sim.recorder().samples().size());
    for (const Sample& smp : sim.recorder().samples())
        in.push_back({{{smp.q[0], smp.q[1]}, {smp.dq[0], smp.dq[1]}},
                      evaluateReference(s.reference, smp.t, start),
                      smp.t});
    return in;
}

std::shared_ptr<const NominalModel> nominalModel(const Scenario& s, ControllerKind k) {
    if (usesFuzzyModel(k)) return std::make_shared<FuzzyNominalModel>(s.arm, s.fuzzy);
    return std::make_shared<ExactNominalModel>(s.arm);
}

// (d) Each controller's compute() alone, over the recorded inputs.
void controllers(const Scenario& s, const Options& o, std::vector<Figure>& out) {
    const std::vector<Input> in = recordInputs(s, 1000);
    for (ControllerKind k : allControllers()) {
        ControlParams cp = s.control;
        cp.controller.kind = k;
        const auto c = makeController(cp, nominalModel(s, k));
        const Timing v = timeBatches(
            plan(o, 20000), [] {},
            [&](long i) {
                const Input& u = in[static_cast<std::size_t>(i) % in.size()];
                return c->compute(u.x, u.r, u.t).torque(0);
            });
        const std::string name(toString(k));
        out.push_back({"compute." + name, name + " compute()", "ns", v});
    }
}

// (e) Each type reducer on the 9- and 49-rule bases of the fuzzy nominal model: firings at
// the recorded poses, crisp consequents G1(q_i) at the rules' equilibria as the model has
// them; then the model's evaluate() with that reducer, as the controller calls it.
void reducers(const Scenario& s, const Options& o, std::vector<Figure>& out) {
    const std::vector<Input> in = recordInputs(s, 1000);
    constexpr std::array<TypeReducerKind, 6> kinds{
        TypeReducerKind::Paper, TypeReducerKind::KarnikMendel, TypeReducerKind::EnhancedKM,
        TypeReducerKind::Eiasc, TypeReducerKind::NieTan,       TypeReducerKind::Type1};
    const ArmModel exact(s.arm);
    for (int sets : {3, 7}) {
        FuzzyModelParams fp = s.fuzzy;
        fp.setsPerJoint = sets;
        const FuzzyNominalModel base(s.arm, fp);
        const std::size_t n = base.equilibria().size();
        std::vector<double> y(n);
        for (std::size_t i = 0; i < n; ++i) y[i] = exact.gravity(base.equilibria()[i])(0);
        // Firings per input, laid out as typeReduce takes them.
        std::vector<double> lo(in.size() * n), up(in.size() * n);
        std::vector<Firing> f;
        for (std::size_t j = 0; j < in.size(); ++j) {
            base.firings(in[j].x.q, f);
            for (std::size_t i = 0; i < n; ++i) {
                lo[j * n + i] = f[i].lower;
                up[j * n + i] = f[i].upper;
            }
        }
        const std::string rules = std::to_string(n) + " rules";
        for (TypeReducerKind k : kinds) {
            const std::string name(toString(k));
            const Timing v = timeBatches(
                plan(o, 20000), [] {},
                [&](long i) {
                    const std::size_t j = static_cast<std::size_t>(i) % in.size();
                    const std::span<const double> Y(y), L(&lo[j * n], n), U(&up[j * n], n);
                    return defuzzify(k, Y, Y, L, U);
                });
            out.push_back({"reduce." + name + "." + std::to_string(n),
                           "typeReduce " + name + ", " + rules, "ns", v});
            fp.reducer = k;
            const FuzzyNominalModel model(s.arm, fp);
            const Timing m = timeBatches(
                plan(o, 20000), [] {},
                [&](long i) {
                    const ArmState& x = in[static_cast<std::size_t>(i) % in.size()].x;
                    const NominalTerms t = model.evaluate(x.q, x.dq);
                    return t.inertia(0, 1) + t.gravity(0);
                });
            out.push_back({"model." + name + "." + std::to_string(n),
                           "fuzzy model evaluate() (M̂, Ĉq̇, Ĝ), " + name + ", " + rules, "ns", m});
        }
    }
}

// The work of `slidingarm compare`: every controller, one thread per core, each run with
// its own plant and controller, through the same parallel runner (without file output).
Figure compareWall(const Scenario& s, const Options& o) {
    const auto kinds = allControllers();
    std::vector<Scenario> scenarios(kinds.size(), s);
    for (std::size_t i = 0; i < kinds.size(); ++i) scenarios[i].control.controller.kind = kinds[i];
    const auto once = [&] { return runAll(scenarios).front().joints[0].rmsError; };
    // One whole compare per sample, in s: wall time, and CPU time of every thread.
    const int warmup = o.quick ? 0 : 1, reps = o.quick ? 1 : 5;
    std::vector<double> cpu, wall;
    for (int rep = 0; rep < warmup + reps; ++rep) {
        const double c0 = processCpuNs();
        const auto t0 = std::chrono::steady_clock::now();
        keep(once());
        const auto t1 = std::chrono::steady_clock::now();
        const double c1 = processCpuNs();
        if (rep < warmup) continue;
        cpu.push_back((c1 - c0) * 1e-9);
        wall.push_back(std::chrono::duration<double>(t1 - t0).count());
    }
    const Timing v{spread(cpu), spread(wall)};
    return {"compare.wall",
            "compare work (" + std::to_string(kinds.size()) + " controllers, " +
                std::to_string(static_cast<long>(s.loop.duration * s.loop.rate)) + " steps each, " +
                std::string(toString(s.plant.kind)) + "), in-process",
            "s", v};
}

}  // namespace

bool Options::wants(const std::string& group) const {
    return only.empty() || std::find(only.begin(), only.end(), group) != only.end();
}

std::vector<Figure> runBenchmarks(const Scenario& s, const Options& o, int* cpuUsed) {
    std::vector<Figure> out;
    {
        const CpuPin pin(o.cpu);
        if (o.cpu >= 0 && pin.cpu() != o.cpu)
            throw std::invalid_argument("--cpu = " + std::to_string(o.cpu) +
                                        ": not a CPU this process may run on");
        if (cpuUsed) *cpuUsed = pin.cpu();
        if (o.wants("floor")) {
            out.push_back(floorStep(s, o, false));
            out.push_back(floorStep(s, o, true));
        }
        for (bool record : {true, false}) {
            if (o.wants("step") || o.wants("step-bullet"))
                out.push_back(simulationStep(s, PlantKind::Bullet, o, 10000, record));
            if (o.wants("step") || o.wants("step-analytic"))
                out.push_back(simulationStep(s, PlantKind::Analytic, o, 20000, record));
        }
        if (o.wants("controllers")) controllers(s, o, out);
        if (o.wants("reducers")) reducers(s, o, out);
    }
    // After the pin: the compare's threads inherit the affinity of the thread that starts them.
    if (o.wants("compare")) out.push_back(compareWall(s, o));
    return out;
}

const Figure* find(const std::vector<Figure>& figures, const std::string& key) {
    for (const Figure& f : figures)
        if (f.key == key) return &f;
    return nullptr;
}

}  // namespace sa::bench
