"""`import slidingarm` against the command line: the same results bit for bit, the same
messages for bad input, and trajectories that are views, not copies.
Run by CTest with PYTHONPATH at the build's python/ and SLIDINGARM at the program."""
import csv
import json
import os
import subprocess

import numpy as np
import pytest

import slidingarm

PROGRAM = os.environ["SLIDINGARM"]


def cli(*args, check=True):
    return subprocess.run([PROGRAM, *args], capture_output=True, text=True, check=check)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(cell):
    return None if cell == "" else float(cell)


@pytest.fixture(scope="module")
def sine_cli(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    cli("run", ":paper-sine", "--out", str(out))
    return read_csv(out / "trajectory.csv"), json.loads((out / "metrics.json").read_text())


def test_a_run_is_the_command_lines_to_the_bit(sine_cli):
    rows, metrics = sine_cli
    r = slidingarm.run(":paper-sine")
    assert r.status == "finished" and r.steps == len(rows)
    assert list(r.trajectory) == list(rows[0])  # the same columns, in trajectory.csv's order
    for name, column in r.trajectory.items():
        want = np.array([float(row[name]) for row in rows])
        assert np.array_equal(column, want), name
    for j, joint in enumerate(metrics["joints"]):
        assert r.metrics[j]["rmsError"] == joint["rmsError"]
        assert r.metrics[j]["steadyRms"] == joint["steadyRms"]
        assert r.metrics[j]["chattering"] == joint["chattering"]


def test_the_trajectory_is_a_read_only_view_of_one_buffer():
    r = slidingarm.run(":paper-sine", loop={"duration": 0.5})
    e1, t = r.trajectory["e1"], r.trajectory["t"]
    assert not e1.flags["OWNDATA"] and not e1.flags["WRITEABLE"]
    assert e1.base is t.base  # both views hold the one buffer of samples
    with pytest.raises(ValueError):
        e1[0] = 1.0
    del r  # the views keep the samples alive
    assert np.isfinite(e1).all() and t[-1] > t[0]


def test_overrides_are_a_scenario_files_values(tmp_path):
    changed = slidingarm.scenario(":paper-sine", controller={"kind": "smc"},
                                  reaching__k01=10, **{"loop.duration": 2})
    assert changed["controller"]["kind"] == "smc" and changed["reaching"]["k01"] == 10
    path = tmp_path / "changed.json"
    path.write_text(json.dumps(changed))
    cli("run", str(path), "--out", str(tmp_path / "out"))
    rows = read_csv(tmp_path / "out" / "trajectory.csv")
    r = slidingarm.run(":paper-sine", controller={"kind": "smc"}, reaching__k01=10,
                       **{"loop.duration": 2})
    assert np.array_equal(r.trajectory["tau1"], [float(row["tau1"]) for row in rows])
    assert slidingarm.run(path).trajectory["tau1"].tolist() == r.trajectory["tau1"].tolist()


def test_compare_is_the_command_lines_table(tmp_path):
    cli("compare", ":paper-table1", "--controllers", "nftsmc-t2,smc,ctc", "--duration", "3",
        "--out", str(tmp_path))
    rows = read_csv(tmp_path / "comparison.csv")
    got = slidingarm.compare(":paper-table1", controllers="nftsmc-t2,smc,ctc",
                             loop={"duration": 3})
    records = got.to_dict("records") if hasattr(got, "to_dict") else got
    assert len(records) == len(rows)
    for rec, row in zip(records, rows):
        assert list(rec) == list(row)
        for key, cell in row.items():
            if key in ("controller", "status", "note"):
                assert rec[key] == cell, key
            elif key == "joint":
                assert rec[key] == int(cell)
            else:
                want = number(cell)
                assert (rec[key] is None and want is None) or rec[key] == want, key


@pytest.mark.parametrize("overrides", [{"reaching.k01": -1}, {"loop": {"rate": 0}},
                                        {"controller": {"kind": "pid"}},
                                        {"sensor.velocity": "guess"}])
def test_a_bad_value_raises_the_command_lines_message(tmp_path, overrides):
    d = json.loads(json.dumps(slidingarm.scenario(":paper-sine")))
    for key, value in overrides.items():
        if "." in key:
            section, name = key.split(".")
            d[section][name] = value
        else:
            d[key].update(value)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(d))
    printed = cli("run", str(path), "--out", str(tmp_path / "out"), check=False)
    assert printed.returncode == 2
    with pytest.raises(ValueError) as e:
        slidingarm.run(path)
    assert str(e.value) in printed.stderr
    with pytest.raises(ValueError) as e:
        slidingarm.run(":paper-sine", **overrides)
    message = str(e.value)
    assert message.split(": ", 1)[1] in printed.stderr  # the same rule, its origin aside


def test_unknown_inputs_are_refused():
    with pytest.raises(ValueError, match="nope"):
        slidingarm.run(":nope")
    with pytest.raises(ValueError, match="section"):
        slidingarm.run(":paper-sine", k01=3)
    with pytest.raises(TypeError):
        slidingarm.run(42)
    assert ":paper-table1" in slidingarm.presets()
    assert slidingarm.CONTROLLERS[0] == "nftsmc-t2" and "sta" in slidingarm.CONTROLLERS


def test_a_sweep_is_the_command_lines_sweep_csv(tmp_path):
    cli("sweep", ":paper-table1", "--vary", "uncertainty.percent=-10:10:3", "--vary",
        "disturbance.amplitude=0:2:2", "--controllers", "smc,nftsmc", "--duration", "1",
        "--out", str(tmp_path), "--quiet")
    want = (tmp_path / "sweep.csv").read_text()
    kw = dict(vary={"uncertainty.percent": (-10, 10, 3), "disturbance.amplitude": (0, 2, 2)},
              controllers="smc,nftsmc", loop={"duration": 1})
    assert slidingarm.sweep_csv(":paper-table1", **kw) == want
    rows = slidingarm.sweep(":paper-table1", **kw)
    rows = rows.to_dict("records") if hasattr(rows, "to_dict") else rows
    cells = read_csv(tmp_path / "sweep.csv")
    assert len(rows) == len(cells) == 24
    for mine, row in zip(rows, cells):
        assert mine["controller"] == row["controller"] and mine["joint"] == int(row["joint"])
        for f in ("uncertainty.percent", "rmsError", "chattering", "steadyRms", "settlingTime"):
            assert mine[f] == number(row[f]) or (mine[f] is None and row[f] == ""), f


def test_a_monte_carlo_sweep_and_bad_plans():
    kw = dict(controllers=["smc"], loop={"duration": 0.5})
    rows = slidingarm.sweep(":paper-table1", draws=3, spread={"uncertainty.percent": 5}, seed=7, **kw)
    rows = rows.to_dict("records") if hasattr(rows, "to_dict") else rows
    assert len(rows) == 6 and all(abs(r["uncertainty.percent"] - 10) <= 5 for r in rows)
    with pytest.raises(ValueError, match="unknown field nosuch.field"):
        slidingarm.sweep(":paper-table1", vary={"nosuch.field": (0, 1, 2)}, **kw)
    with pytest.raises(ValueError, match="give either a grid"):
        slidingarm.sweep(":paper-table1", **kw)
    with pytest.raises(ValueError, match="unknown controller nolaw"):
        slidingarm.sweep(":paper-table1", vary={"uncertainty.percent": (0, 1, 2)},
                         controllers=["nolaw"])


def test_a_tuning_is_the_command_lines_tuning_csv(tmp_path):
    cli("tune", ":paper-table1", "--controllers", "smc,ctc", "--budget", "maxTorque<=25",
        "--evals", "12", "--train", "uncertainty.percent=0,10", "--validate",
        "uncertainty.percent=5", "--duration", "1", "--jobs", "2", "--out", str(tmp_path),
        "--quiet")
    want = read_csv(tmp_path / "tuning.csv")
    rows = slidingarm.tune(":paper-table1", "smc,ctc", "maxTorque<=25", evaluations=12,
                           train="uncertainty.percent=0,10", jobs=2, loop={"duration": 1})
    rows = rows.to_dict("records") if hasattr(rows, "to_dict") else rows
    assert len(rows) == len(want) > 12
    for mine, row in zip(rows, want):
        for k in ("controller", "search", "status"):
            assert mine[k] == row[k], k
        assert mine["evaluation"] == int(row["evaluation"])
        assert mine["feasible"] == (row["feasible"] == "1")
        for k in ("objective", "maxTorque", "bestSoFar", "linear.lambda", "reaching.k01", "ctc.kp",
                  "ctc.kd"):
            got = mine[k]
            got = None if got is None or (isinstance(got, float) and got != got) else got
            assert got == number(row[k]), (k, mine["evaluation"])
    with pytest.raises(ValueError, match="budget: is required"):
        slidingarm.tune(":paper-table1", "smc", "", evaluations=2)
    with pytest.raises(ValueError, match="unknown controller nolaw"):
        slidingarm.tune(":paper-table1", "nolaw", "maxTorque<=25", evaluations=2)


def test_a_study_is_the_command_lines_study(tmp_path):
    """study() runs the protocol of `slidingarm study`: the same rows to the byte and the
    same verdict; bad options raise ValueError naming the option."""
    options = ["--controllers", "smc,ctc", "--plant", "analytic", "--duration", "0.5",
               "--objective", "rms", "--seeds", "2", "--evals-per-gain", "4", "--validate",
               "3", "--stress", "2", "--budget", "maxTorque<=60,chattering<=80", "--fronts",
               "40,80"]
    done = cli("study", ":paper-table1", *options, "--quiet", "--out", str(tmp_path),
               check=False)
    assert done.returncode in (0, 4), done.stderr  # 4: a law met the budget in no search
    out = done.stdout
    s = slidingarm.study(":paper-table1", controllers="smc,ctc", objective="rms", seeds=2,
                         evals_per_gain=4, validate=3, stress=2,
                         budget="maxTorque<=60,chattering<=80", fronts=[40, 80],
                         plant={"kind": "analytic"}, loop={"duration": 0.5})
    assert s["searches_csv"] == (tmp_path / "searches.csv").read_text()
    assert s["scenarios_csv"] == (tmp_path / "scenarios.csv").read_text()
    printed = [line.strip() for line in out.splitlines() if line.startswith("  **")]
    assert s["verdict"] == printed
    laws = s["laws"]
    laws = laws.to_dict("records") if hasattr(laws, "to_dict") else laws
    want = read_csv(tmp_path / "laws.csv")
    assert [law["controller"] for law in laws] == [row["controller"] for row in want]
    assert [law["place"] for law in laws] == [int(row["place"]) for row in want]
    with pytest.raises(ValueError, match="envelope: 'nosuch.field=0..1': unknown field"):
        slidingarm.study(":paper-table1", envelope="nosuch.field=0..1")
    with pytest.raises(ValueError, match="level: must be in"):
        slidingarm.study(":paper-table1", level=0.7)
