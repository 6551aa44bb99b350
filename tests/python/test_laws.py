"""A law written in Python beside the built-in ones: the same arithmetic as ctc gives the
same run to the last bit, bad laws fail with the law's name and the time, and the law
meets compare and sweep as a built-in law does."""
import math

import numpy as np
import pytest

import slidingarm

SCENARIO = ":paper-table1"  # the nominal model differs from the plant there


class PythonCtc:
    """Computed torque as the built-in ctc writes it: Γ = M̂(q̈d − kd ė − kp e) + Ĉq̇ + Ĝ,
    each sum in the C++ order (Eigen's 2×2 product is m00 v0 + m01 v1 per row)."""

    def __init__(self, kp, kd):
        self.kp, self.kd = kp, kd
        self.model = slidingarm.nominal_model(SCENARIO)
        self.steps = 0

    def reset(self):
        self.steps = 0

    def compute(self, t, q, dq, qd, dqd, ddqd):
        self.steps += 1
        e, de = q - qd, dq - dqd
        v = ddqd - self.kd * de - self.kp * e
        m, c, g = self.model.terms(q, dq)
        mv = np.array([m[0, 0] * v[0] + m[0, 1] * v[1], m[1, 0] * v[0] + m[1, 1] * v[1]])
        return mv + c + g


# ctc's own ranges and defaults, so that a tuning searches the same box.
slidingarm.register_law("pyctc", PythonCtc, gains={"kp": (0, 1e4, 52.0), "kd": (0, 1e3, 14.4)},
                        title="computed torque, in Python")


def test_a_python_ctc_is_the_built_in_ctc_to_the_bit():
    mine = slidingarm.run(SCENARIO, controller={"kind": "pyctc"}, pyctc={"kp": 60, "kd": 15.5})
    ctc = slidingarm.run(SCENARIO, controller={"kind": "ctc"}, ctc={"kp": 60, "kd": 15.5})
    assert mine.controller == "pyctc" and mine.status == "finished" and mine.steps == ctc.steps
    for name in ("q1", "q2", "dq1", "dq2", "e1", "e2", "tau1", "tau2", "tauapplied1"):
        assert np.array_equal(mine.trajectory[name], ctc.trajectory[name]), name
    for a, b in zip(mine.metrics, ctc.metrics):
        assert a["rmsError"] == b["rmsError"] and a["chattering"] == b["chattering"]


def test_the_law_takes_its_gains_and_defaults():
    seen = {}

    def make(k):
        seen["k"] = k
        return lambda t, q, dq, qd, dqd, ddqd: -k * (q - qd) - 2 * math.sqrt(k) * (dq - dqd)

    slidingarm.register_law("pd", make, gains={"k": (0.1, 1e4, 400.0)})
    slidingarm.run(SCENARIO, controller={"kind": "pd"}, loop={"duration": 0.01})
    assert seen["k"] == 400.0
    slidingarm.run(SCENARIO, controller={"kind": "pd"}, pd__k=900, loop={"duration": 0.01})
    assert seen["k"] == 900.0
    assert slidingarm.laws()["pd"] == {"k": (0.1, 1e4, 400.0)}


def test_reset_starts_each_run_afresh():
    law = PythonCtc(52.0, 14.4)
    slidingarm.register_law("same", lambda: law)
    slidingarm.run(SCENARIO, controller={"kind": "same"}, loop={"duration": 0.1, "rate": 1000})
    assert law.steps == 100  # compute once per control step, after reset()


def test_unknown_laws_and_gains_are_refused():
    with pytest.raises(ValueError, match="controller.kind"):
        slidingarm.run(SCENARIO, controller={"kind": "nosuchlaw"})
    with pytest.raises(ValueError, match="pyctc.kx: unknown field; the gains of pyctc are kp, kd"):
        slidingarm.run(SCENARIO, controller={"kind": "pyctc"}, pyctc__kx=1)
    with pytest.raises(ValueError, match=r"pyctc.kp = 20000 is out of range: must be in \[0, 10000\]"):
        slidingarm.run(SCENARIO, controller={"kind": "pyctc"}, pyctc__kp=20000)
    with pytest.raises(ValueError, match="a built-in law has that name"):
        slidingarm.register_law("ctc", PythonCtc)
    with pytest.raises(ValueError, match="a scenario section's name"):
        slidingarm.register_law("loop", PythonCtc)
    with pytest.raises(ValueError, match="lo < hi"):
        slidingarm.register_law("bad", PythonCtc, gains={"kp": (5, 1, 2)})
    with pytest.raises(ValueError, match="log scale around the default, which must be > 0"):
        slidingarm.register_law("bad", PythonCtc, gains={"kp": (0, 1e4, 0)})


def test_a_torque_of_the_wrong_shape_names_the_law_and_the_time():
    slidingarm.register_law("three", lambda: (lambda t, q, dq, qd, dqd, ddqd: np.zeros(3)))
    with pytest.raises(ValueError, match=r"law three at t = 0 s: compute returned .*not two torques"):
        slidingarm.run(SCENARIO, controller={"kind": "three"})


def test_an_exception_in_the_law_names_the_law_and_the_time():
    def law(t, q, dq, qd, dqd, ddqd):
        if t >= 0.5:
            raise ZeroDivisionError("the law's own bug")
        return np.zeros(2)

    slidingarm.register_law("broken", lambda: law)
    with pytest.raises(RuntimeError, match=r"law broken at t = 0.5 s: ZeroDivisionError: the law's own bug"):
        slidingarm.run(SCENARIO, controller={"kind": "broken"})


def test_the_law_in_compare_beside_the_built_in_laws():
    rows = slidingarm.compare(SCENARIO, controllers=[*slidingarm.CONTROLLERS, "pyctc"],
                              loop={"duration": 2}, pyctc={"kp": 52, "kd": 14.4})
    rows = rows.to_dict("records") if hasattr(rows, "to_dict") else rows
    by = {(r["controller"], r["joint"]): r for r in rows}
    assert {c for c, _ in by} == {*slidingarm.CONTROLLERS, "pyctc"}
    for j in (1, 2):  # the default gains of ctc, so the same row
        mine, ctc = by[("pyctc", j)], by[("ctc", j)]
        assert {k: v for k, v in mine.items() if k != "controller"} == \
               {k: v for k, v in ctc.items() if k != "controller"}


def test_the_law_in_a_sweep_is_the_built_in_ctcs_map():
    kw = dict(vary={"uncertainty.percent": (-10, 10, 3)}, loop={"duration": 1})
    mine = slidingarm.sweep_csv(SCENARIO, controllers=["pyctc"], **kw)
    ctc = slidingarm.sweep_csv(SCENARIO, controllers=["ctc"], **kw)
    assert mine.replace("pyctc", "ctc") == ctc
    with pytest.raises(ValueError, match="one law registered from Python at a time"):
        slidingarm.sweep_csv(SCENARIO, controllers=["pyctc", "pd"], **kw)


def test_a_sweep_varies_the_laws_gain_as_a_built_in_one():
    kw = dict(loop={"duration": 0.5})
    mine = slidingarm.sweep_csv(SCENARIO, vary={"pyctc.kp": (20, 80, 3)}, controllers=["pyctc"], **kw)
    ctc = slidingarm.sweep_csv(SCENARIO, vary={"ctc.kp": (20, 80, 3)}, controllers=["ctc"], **kw)
    assert mine.replace("pyctc", "ctc") == ctc


def test_a_tuning_of_the_law_is_ctcs_tuning():
    kw = dict(budget="maxTorque<=25", evaluations=10, train="uncertainty.percent=0,10", seed=3,
              loop={"duration": 0.5})
    mine = slidingarm.tune(SCENARIO, ["pyctc"], **kw)
    ctc = slidingarm.tune(SCENARIO, ["ctc"], **kw)
    mine = mine.to_dict("records") if hasattr(mine, "to_dict") else mine
    ctc = ctc.to_dict("records") if hasattr(ctc, "to_dict") else ctc
    assert len(mine) == len(ctc) == 10
    for a, b in zip(mine, ctc):
        assert a["controller"] == "pyctc" and b["controller"] == "ctc"
        assert (a["pyctc.kp"], a["pyctc.kd"]) == (b["ctc.kp"], b["ctc.kd"])
        for k in ("search", "status", "objective", "maxTorque", "feasible", "bestSoFar"):
            assert a[k] == b[k] or (a[k] != a[k] and b[k] != b[k]), k
