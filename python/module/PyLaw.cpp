#include "PyLaw.h"

#include <pybind11/numpy.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "control/ExternalLaws.h"

namespace sa::py {

namespace pyb = pybind11;

namespace {

// "law mypd at t = 0.25 s: " before what went wrong.
std::string where(const std::string& name, double t) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " at t = %g s: ", t);
    return std::string("law ").append(name).append(buf);
}

// A fresh NumPy array of the two joints' values (the law may keep it). NumPy's own
// constructor, not array_t's: no shape vectors to allocate at each step.
pyb::object pair(const Vec2& v) {
    const auto& api = pyb::detail::npy_api::get();
    Py_intptr_t dims[1] = {2};
    PyObject* a = api.PyArray_NewFromDescr_(
        api.PyArray_Type_, api.PyArray_DescrFromType_(pyb::detail::npy_api::NPY_DOUBLE_), 1, dims,
        nullptr, nullptr, 0, nullptr);
    if (!a) throw pyb::error_already_set();
    auto* d = reinterpret_cast<double*>(pyb::detail::array_proxy(a)->data);
    d[0] = v[0];
    d[1] = v[1];
    return pyb::reinterpret_steal<pyb::object>(a);
}

class PyLaw final : public Controller {
  public:
    PyLaw(ControllerKind kind, std::string name, pyb::object law)
        : kind_(kind), name_(std::move(name)), law_(std::move(law)) {
        compute_ = pyb::hasattr(law_, "compute") ? law_.attr("compute") : law_;
        if (pyb::hasattr(law_, "reset")) reset_ = law_.attr("reset");
    }
    ~PyLaw() override {
        pyb::gil_scoped_acquire gil;
        compute_ = pyb::object();
        reset_ = pyb::object();
        law_ = pyb::object();
    }

    ControlOutput compute(const ArmState& x, const ReferenceSample& r, double t) const override {
        pyb::gil_scoped_acquire gil;
        ControlOutput out;
        try {
            const pyb::object tau =
                compute_(t, pair(x.q), pair(x.dq), pair(r.q), pair(r.dq), pair(r.ddq));
            const auto a = pyb::array_t<double, pyb::array::forcecast>::ensure(tau);
            if (!a || a.ndim() != 1 || a.shape(0) != 2)
                throw std::invalid_argument(
                    where(name_, t)
                        .append("compute returned ")
                        .append(pyb::str(pyb::repr(tau)).cast<std::string>())
                        .append(", not two torques (N·m)"));
            out.torque = Vec2(a.at(0), a.at(1));
        } catch (pyb::error_already_set& e) {
            throw std::runtime_error(where(name_, t).append(e.what()));
        }
        out.equivalent = out.torque;
        return out;
    }
    void reset() override {
        if (!reset_) return;
        pyb::gil_scoped_acquire gil;
        try {
            reset_();
        } catch (pyb::error_already_set& e) {
            throw std::runtime_error(
                std::string("law ").append(name_).append(" reset(): ").append(e.what()));
        }
    }
    void setParams(const ControlParams&) override {}
    [[nodiscard]] ControllerKind kind() const override { return kind_; }

  private:
    ControllerKind kind_;
    std::string name_;
    pyb::object law_, compute_, reset_;
};

}  // namespace

ControllerKind registerPythonLaw(const std::string& name, const std::string& title,
                                 std::vector<ExternalGain> gains, pyb::object factory) {
    // The factory is kept for the life of the process (a law registered anew keeps the old
    // one too): never released at exit, when Python may be gone.
    auto* keep = new pyb::object(std::move(factory));
    std::vector<std::string> names;
    for (const ExternalGain& g : gains) names.push_back(g.name);
    const ControllerKind kind = registerExternalLaw(
        name, title, std::move(gains), [keep, names, name](const ControlParams& p) {
            pyb::gil_scoped_acquire gil;
            pyb::dict kwargs;
            for (std::size_t i = 0; i < names.size(); ++i)
                kwargs[pyb::str(names[i])] = p.external.values[i];
            try {
                return std::unique_ptr<Controller>(
                    new PyLaw(p.controller.kind, name, (*keep)(**kwargs)));
            } catch (pyb::error_already_set& e) {
                throw std::runtime_error(
                    std::string("law ").append(name).append(": ").append(e.what()));
            }
        });
    return kind;
}

}  // namespace sa::py
