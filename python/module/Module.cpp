// The binding of `slidingarm._core`: scenarios in as JSON text (so every value meets the
// file reader's checks), runs out as NumPy views of the recorded samples and dicts of
// metrics. The package (slidingarm/__init__.py) gives it its Python shape.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <stdexcept>

#include "PyLaw.h"
#include "PyRun.h"
#include "PyScenario.h"
#include "PyStudy.h"
#include "PySweep.h"
#include "PyTune.h"
#include "control/ControllerRegistry.h"
#include "control/ExternalLaws.h"
#include "dynamics/NominalModel.h"
#include "io/ScenarioIo.h"
#include "run/ParallelRunner.h"
#include "run/RunReport.h"

namespace py = pybind11;

namespace {

using sa::py::RunOutput;

// Every figure of one joint by the name metricTable() gives it (as sweep.csv and --budget
// name them), itae beside; a missing figure is None.
py::dict jointMetrics(const sa::JointMetrics& m) {
    py::dict d;
    for (const sa::MetricInfo& info : sa::metricTable()) {
        const std::optional<double> v = info.get(m);
        d[py::str(std::string(info.name))] = v ? py::object(py::float_(*v)) : py::none();
    }
    d["itae"] = m.itae;
    return d;
}

py::dict report(const sa::RunResult& r) {
    py::dict d;
    d["controller"] = std::string(toString(r.scenario.control.controller.kind));
    d["status"] = sa::statusName(r);
    d["message"] = r.message;
    d["steps"] = r.steps;
    d["total_steps"] = r.totalSteps;
    d["time"] = r.time;
    py::list joints;
    for (const sa::JointMetrics& m : r.joints) joints.append(jointMetrics(m));
    d["metrics"] = joints;
    d["note"] = sa::runNote(r);  // why a figure is missing, as comparison.csv's note
    d["duration_note"] = r.durationNote;
    return d;
}

// trajectory.csv's columns in its order, each a strided view into the samples.
struct Column {
    const char* name;
    std::size_t offset;  // bytes into a Sample
};

constexpr std::size_t at(std::size_t member, int joint) {
    return member + std::size_t(joint) * sizeof(double);
}

std::vector<Column> trajectoryColumns() {
    using S = sa::Sample;
    std::vector<Column> c{{"t", offsetof(S, t)}};
    const std::pair<const char*, std::size_t> pairs[] = {{"q", offsetof(S, q)},
                                                         {"dq", offsetof(S, dq)},
                                                         {"qd", offsetof(S, qd)},
                                                         {"e", offsetof(S, e)},
                                                         {"tau", offsetof(S, tau)},
                                                         {"s", offsetof(S, s)},
                                                         {"dqd", offsetof(S, dqd)},
                                                         {"de", offsetof(S, de)},
                                                         {"taueq", offsetof(S, tauEq)},
                                                         {"tausw", offsetof(S, tauSw)},
                                                         {"dist", offsetof(S, dist)},
                                                         {"statenorm", offsetof(S, stateNorm)},
                                                         {"qmeas", offsetof(S, qMeas)},
                                                         {"dqmeas", offsetof(S, dqMeas)},
                                                         {"tauapplied", offsetof(S, tauApplied)}};
    static std::vector<std::string> names;  // the columns' names live as long as the module
    if (names.empty())
        for (const auto& [stem, off] : pairs)
            for (const char* j : {"1", "2"}) names.push_back(std::string(stem).append(j));
    std::size_t k = 0;
    for (const auto& [stem, off] : pairs)
        for (int j = 0; j < 2; ++j) c.push_back({names[k++].c_str(), at(off, j)});
    return c;
}

// The columns as read-only NumPy views that keep the samples alive.
py::dict trajectory(const std::shared_ptr<RunOutput>& out) {
    py::dict d;
    // The capsule owns a reference to the run: each view holds the capsule.
    auto* keep = new std::shared_ptr<RunOutput>(out);
    py::capsule owner(keep, [](void* p) { delete static_cast<std::shared_ptr<RunOutput>*>(p); });
    const auto* base = reinterpret_cast<const char*>(out->samples.data());
    const auto n = static_cast<py::ssize_t>(out->samples.size());
    for (const Column& c : trajectoryColumns()) {
        py::array_t<double> a({n}, {static_cast<py::ssize_t>(sizeof(sa::Sample))},
                              reinterpret_cast<const double*>(base + c.offset), owner);
        py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
        d[c.name] = a;
    }
    return d;
}

// The scenario (JSON text) read and checked, carrying an external law's gains.
sa::Scenario readWithGains(const std::string& json, const std::string& origin,
                           const std::vector<double>& gains) {
    sa::Scenario s = sa::py::readScenario(json, origin);
    if (gains.size() > s.control.external.values.size())
        throw std::invalid_argument("more gains than a law may have");
    for (std::size_t i = 0; i < gains.size(); ++i) s.control.external.values[i] = gains[i];
    return s;
}

// Releases the GIL for built-in laws' runs; keeps it for a Python law's, whose every step
// takes it anyway (so it stays on this thread, and the steps pay nothing to take it).
class ReleaseUnless {
  public:
    explicit ReleaseUnless(bool pythonLaw) {
        if (!pythonLaw) free_.emplace();
    }

  private:
    std::optional<py::gil_scoped_release> free_;
};

bool namesPythonLaw(const std::vector<std::string>& names) {
    for (const std::string& n : names) {
        sa::ControllerKind k{};
        if (sa::parseController(n, k) && sa::isExternal(k)) return true;
    }
    return false;
}

// Every scenario run to its end, built-in laws in parallel on `jobs` threads and without
// the GIL; a Python law's runs one after another on this thread, each step taking the GIL.
std::vector<sa::RunResult> runEvery(const std::vector<sa::Scenario>& scenarios, std::size_t jobs) {
    std::vector<sa::Scenario> builtIn;
    std::vector<std::size_t> builtInAt, externalAt;
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
        if (sa::isExternal(scenarios[i].control.controller.kind)) {
            externalAt.push_back(i);
        } else {
            builtIn.push_back(scenarios[i]);
            builtInAt.push_back(i);
        }
    }
    std::vector<sa::RunResult> out(scenarios.size());
    {
        py::gil_scoped_release free;
        std::vector<sa::RunResult> rs = sa::runAll(builtIn, jobs);
        for (std::size_t k = 0; k < rs.size(); ++k) out[builtInAt[k]] = std::move(rs[k]);
    }
    for (std::size_t i : externalAt) out[i] = sa::simulate(scenarios[i]);
    return out;
}

// One law's tuning: the searched gains' paths, every evaluation, the best one's index.
py::dict tuning(const sa::TuneResult& r, const sa::TuneSettings& st) {
    py::dict d;
    d["controller"] = std::string(toString(r.controller));
    py::list paths;
    for (const sa::TunedGain& g : r.box) paths.append(g.field.path);
    d["gains"] = paths;
    py::list budgets;
    for (const sa::Budget& b : st.budgets) budgets.append(std::string(toString(b.metric)));
    d["budgets"] = budgets;
    py::list evals;
    for (const sa::PointEvaluation& e : r.evaluations) {
        py::dict x;
        x["evaluation"] = e.index;
        x["search"] = e.local ? "local" : "global";
        x["status"] = std::string(toString(e.status));
        x["objective"] =
            e.status == sa::PointStatus::Ran ? py::object(py::float_(e.objective)) : py::none();
        x["budget_values"] = e.budgetValues;
        x["feasible"] = e.feasible(st.budgets);
        x["gains"] = e.gains;
        x["note"] = e.note;
        evals.append(x);
    }
    d["evaluations"] = evals;
    d["best"] = r.best ? py::object(py::int_(r.best->index)) : py::none();
    return d;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
    m.doc() = "slidingarm's core: runs, comparisons and scenarios (see the slidingarm package)";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const std::invalid_argument& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
    });

    py::class_<sa::py::SweepRequest>(m, "SweepRequest")
        .def(py::init<>())
        .def_readwrite("grid", &sa::py::SweepRequest::grid)
        .def_readwrite("draws", &sa::py::SweepRequest::draws)
        .def_readwrite("seed", &sa::py::SweepRequest::seed)
        .def_readwrite("spreads", &sa::py::SweepRequest::spreads)
        .def_readwrite("controllers", &sa::py::SweepRequest::controllers)
        .def_readwrite("jobs", &sa::py::SweepRequest::jobs);

    py::class_<sa::py::TuneRequest>(m, "TuneRequest")
        .def(py::init<>())
        .def_readwrite("controllers", &sa::py::TuneRequest::controllers)
        .def_readwrite("train", &sa::py::TuneRequest::train)
        .def_readwrite("budget", &sa::py::TuneRequest::budget)
        .def_readwrite("objective", &sa::py::TuneRequest::objective)
        .def_readwrite("aggregate", &sa::py::TuneRequest::aggregate)
        .def_readwrite("evaluations", &sa::py::TuneRequest::evaluations)
        .def_readwrite("seed", &sa::py::TuneRequest::seed)
        .def_readwrite("jobs", &sa::py::TuneRequest::jobs);

    py::class_<sa::py::StudyRequest>(m, "StudyRequest")
        .def(py::init<>())
        .def_readwrite("controllers", &sa::py::StudyRequest::controllers)
        .def_readwrite("quick", &sa::py::StudyRequest::quick)
        .def_readwrite("seeds", &sa::py::StudyRequest::seeds)
        .def_readwrite("first_seed", &sa::py::StudyRequest::firstSeed)
        .def_readwrite("budget", &sa::py::StudyRequest::budget)
        .def_readwrite("objective", &sa::py::StudyRequest::objective)
        .def_readwrite("aggregate", &sa::py::StudyRequest::aggregate)
        .def_readwrite("envelope", &sa::py::StudyRequest::envelope)
        .def_readwrite("validate", &sa::py::StudyRequest::validate)
        .def_readwrite("stress", &sa::py::StudyRequest::stress)
        .def_readwrite("evals_per_gain", &sa::py::StudyRequest::evaluationsPerGain)
        .def_readwrite("fronts", &sa::py::StudyRequest::fronts)
        .def_readwrite("no_fronts", &sa::py::StudyRequest::noFronts)
        .def_readwrite("level", &sa::py::StudyRequest::level)
        .def_readwrite("draw_seed", &sa::py::StudyRequest::drawSeed)
        .def_readwrite("jobs", &sa::py::StudyRequest::jobs);

    m.def("scenario_json", &sa::py::scenarioJson, py::arg("spec"),
          "The scenario of a preset (':paper-sine') or a file, as JSON text.");
    m.def(
        "normalize",
        [](const std::string& json, const std::string& origin) {
            return sa::io::scenarioToJson(sa::py::readScenario(json, origin)).toStdString();
        },
        py::arg("json"), py::arg("origin"),
        "The scenario (JSON text) checked and written out whole, as a file would hold it.");
    m.def(
        "controllers",
        [] {
            std::vector<std::string> out;
            for (std::string_view n : sa::controllerNames()) out.emplace_back(n);
            return out;
        },
        "The built-in laws' names, in the registry's order (the command line's `all`).");
    m.def(
        "presets",
        [] {
            std::vector<std::pair<std::string, std::string>> out;
            for (const sa::io::PresetInfo& p : sa::io::presets())
                out.emplace_back(std::string(":").append(p.name.toStdString()),
                                 p.description.toStdString());
            return out;
        },
        "The shipped scenarios: (':name', description) pairs.");
    m.def(
        "run",
        [](const std::string& json, const std::string& origin, const std::vector<double>& gains) {
            const sa::Scenario s = readWithGains(json, origin, gains);
            std::shared_ptr<RunOutput> out;
            {
                const ReleaseUnless free(sa::isExternal(s.control.controller.kind));
                out = std::make_shared<RunOutput>(sa::py::runScenario(s));
            }
            py::dict d = report(out->result);
            d["trajectory"] = trajectory(out);
            return d;
        },
        py::arg("json"), py::arg("origin"), py::arg("gains") = std::vector<double>{},
        "One run of the scenario (JSON text; `gains`: an external law's): its report and "
        "trajectory columns.");
    m.def(
        "run_all",
        [](const std::vector<std::string>& jsons, const std::string& origin, std::size_t jobs,
           const std::vector<std::vector<double>>& gains) {
            std::vector<sa::Scenario> scenarios;
            for (std::size_t i = 0; i < jsons.size(); ++i)
                scenarios.push_back(readWithGains(
                    jsons[i], origin, i < gains.size() ? gains[i] : std::vector<double>{}));
            const std::vector<sa::RunResult> rs = runEvery(scenarios, jobs);
            py::list out;
            for (const sa::RunResult& r : rs) out.append(report(r));
            return out;
        },
        py::arg("jsons"), py::arg("origin"), py::arg("jobs") = 0,
        py::arg("gains") = std::vector<std::vector<double>>{},
        "Runs every scenario (JSON texts) in parallel, as compare does: their reports. A "
        "Python law's runs go one after another, holding the GIL at each step.");
    py::class_<sa::ExactNominalModel>(
        m, "NominalModel",
        "The exact nominal model M̂, Ĉ, Ĝ of a scenario's arm (JSON text), as ctc and the "
        "sliding-mode laws on the exact model evaluate it.")
        .def(py::init([](const std::string& json, const std::string& origin) {
                 return sa::ExactNominalModel(sa::py::readScenario(json, origin).arm);
             }),
             py::arg("json"), py::arg("origin"))
        .def(
            "terms",
            [](const sa::ExactNominalModel& model, py::array_t<double, py::array::forcecast> q,
               py::array_t<double, py::array::forcecast> dq) {
                if (q.size() != 2 || dq.size() != 2)
                    throw std::invalid_argument("terms(q, dq): q and dq hold two joints each");
                const sa::NominalTerms t =
                    model.evaluate(sa::Vec2(q.at(0), q.at(1)), sa::Vec2(dq.at(0), dq.at(1)));
                py::array_t<double> inertia({2, 2});
                auto mi = inertia.mutable_unchecked<2>();
                for (int i = 0; i < 2; ++i)
                    for (int j = 0; j < 2; ++j) mi(i, j) = t.inertia(i, j);
                py::array_t<double> c(2), g(2);
                for (int i = 0; i < 2; ++i) {
                    c.mutable_at(i) = t.coriolis[i];
                    g.mutable_at(i) = t.gravity[i];
                }
                return py::make_tuple(inertia, c, g);
            },
            py::arg("q"), py::arg("dq"), "(M̂(q), Ĉ(q, q̇) q̇, Ĝ(q)) as NumPy arrays (2×2, 2, 2).");
    m.def(
        "sweep",
        [](const std::string& json, const std::string& origin, const std::vector<double>& gains,
           sa::py::SweepRequest q) {
            const sa::Scenario base = readWithGains(json, origin, gains);
            const ReleaseUnless free(namesPythonLaw(q.controllers));
            return sa::py::sweepCsvText(base, q);
        },
        py::arg("json"), py::arg("origin"), py::arg("gains"), py::arg("request"),
        "The sweep of the scenario (JSON text) as sweep.csv's text.");
    m.def(
        "tune",
        [](const std::string& json, const std::string& origin, const std::vector<double>& gains,
           const sa::py::TuneRequest& q) {
            const sa::Scenario base = readWithGains(json, origin, gains);
            const sa::TuneSettings st = sa::py::tuneSettings(q);
            std::vector<sa::TuneResult> rs;
            {
                const ReleaseUnless free(namesPythonLaw(q.controllers));
                rs = sa::py::tuneLaws(base, q);
            }
            py::list out;
            for (const sa::TuneResult& r : rs) out.append(tuning(r, st));
            return out;
        },
        py::arg("json"), py::arg("origin"), py::arg("gains"), py::arg("request"),
        "Each law of the request tuned on its training set: its evaluations.");
    m.def(
        "study",
        [](const std::string& json, const std::string& origin, const std::vector<double>& gains,
           const sa::py::StudyRequest& q) {
            const sa::Scenario base = readWithGains(json, origin, gains);
            sa::py::StudyOutcome o;
            {
                const py::gil_scoped_release free;
                o = sa::py::runStudy(base, q);
            }
            py::dict d;
            d["verdict"] = o.verdict;
            d["searches_csv"] = sa::searchesCsv(o.records.searches);
            d["scenarios_csv"] = sa::scenariosCsv(o.records.scenarios);
            py::list laws;
            for (const sa::LawSummary& l : o.summary.laws) {
                py::dict x;
                x["controller"] = std::string(toString(l.law));
                x["place"] = l.place;
                x["stress_place"] = l.stressPlace;
                x["searches"] = l.searches;
                x["searches_met_budget"] = l.searchesMet;
                x["objective_mean"] = l.meanObjective;
                x["objective_sd"] = l.sdObjective;
                x["objective_best"] = l.bestObjective;
                x["objective_worst"] = l.worstObjective;
                x["validation_median"] = l.validation.medianObjective;
                x["validation_budget_held"] = l.validation.held;
                x["validation_runs"] = l.validation.runs;
                x["stress_median"] = l.stress.medianObjective;
                x["stress_budget_held"] = l.stress.held;
                x["stress_runs"] = l.stress.runs;
                laws.append(x);
            }
            d["laws"] = laws;
            return d;
        },
        py::arg("json"), py::arg("origin"), py::arg("gains"), py::arg("request"),
        "The whole study of the scenario: its verdict, rows and per-law summary.");
    m.def(
        "register_law",
        [](const std::string& name, const std::string& title,
           const std::vector<std::tuple<std::string, double, double, double>>& gains,
           py::object factory) {
            std::vector<sa::ExternalGain> table;
            for (const auto& [gain, lo, hi, value] : gains) table.push_back({gain, lo, hi, value});
            sa::py::registerPythonLaw(name, title, std::move(table), std::move(factory));
        },
        py::arg("name"), py::arg("title"), py::arg("gains"), py::arg("factory"),
        "Registers a law written in Python: factory(**gains) builds it for each run.");
}
