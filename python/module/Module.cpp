// The binding of `slidingarm._core`: scenarios in as JSON text (so every value meets the
// file reader's checks), runs out as NumPy views of the recorded samples and dicts of
// metrics. The package (slidingarm/__init__.py) gives it its Python shape.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <memory>
#include <stdexcept>

#include "PyRun.h"
#include "PyScenario.h"
#include "control/ControllerRegistry.h"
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
        [](const std::string& json, const std::string& origin) {
            const sa::Scenario s = sa::py::readScenario(json, origin);
            std::shared_ptr<RunOutput> out;
            {
                py::gil_scoped_release free;
                out = std::make_shared<RunOutput>(sa::py::runScenario(s));
            }
            py::dict d = report(out->result);
            d["trajectory"] = trajectory(out);
            return d;
        },
        py::arg("json"), py::arg("origin"),
        "One run of the scenario (JSON text): its report and trajectory columns.");
    m.def(
        "run_all",
        [](const std::vector<std::string>& jsons, const std::string& origin, std::size_t jobs) {
            std::vector<sa::Scenario> scenarios;
            for (const std::string& j : jsons) scenarios.push_back(sa::py::readScenario(j, origin));
            std::vector<sa::RunResult> rs;
            {
                py::gil_scoped_release free;
                rs = sa::runAll(scenarios, jobs);
            }
            py::list out;
            for (const sa::RunResult& r : rs) out.append(report(r));
            return out;
        },
        py::arg("jsons"), py::arg("origin"), py::arg("jobs") = 0,
        "Runs every scenario (JSON texts) in parallel, as compare does: their reports.");
}
