"""slidingarm from Python: the simulator's own core (the same code paths and the same
results, bit for bit, as the `slidingarm` command line), with NumPy arrays out.

    import slidingarm
    r = slidingarm.run(":paper-sine", controller={"kind": "smc"}, **{"reaching.k01": 10})
    r.trajectory["e1"]          # a NumPy view of the recorded samples, no copy
    r.metrics[0]["rmsError"]    # joint 1's figures, named as in sweep.csv
    slidingarm.compare(":paper-table1")   # Table I's records; pandas.DataFrame(...) takes them

A scenario is a preset (":name"), a scenario file's path or a dict shaped like a scenario
file. Overrides are a section's dict (controller={"kind": "smc"}) or one field by its path
("reaching.k01", also written reaching__k01). Every value is checked by the scenario file's
own reader; a bad one raises ValueError with the message the command line prints.
"""
import json
import os

from . import _core

__all__ = ["run", "compare", "presets", "scenario", "Run", "CONTROLLERS"]

#: The built-in laws, in the command line's `all` order (the core's registry).
CONTROLLERS = tuple(_core.controllers())


def presets():
    """The shipped scenarios as {":name": description}."""
    return dict(_core.presets())


def _base(spec):
    if isinstance(spec, dict):
        return json.loads(json.dumps(spec)), "scenario dict"
    if isinstance(spec, os.PathLike):
        spec = os.fspath(spec)
    if not isinstance(spec, str):
        raise TypeError(f"a scenario is a preset name, a file path or a dict, not {type(spec).__name__}")
    return json.loads(_core.scenario_json(spec)), spec


def _apply(d, overrides):
    for key, value in overrides.items():
        path = key.replace("__", ".")
        if "." in path:
            section, name = path.split(".", 1)
            d.setdefault(section, {})
            if not isinstance(d[section], dict):
                raise ValueError(f"{path}: {section} is not a section")
            d[section][name] = value
        elif isinstance(value, dict):
            d.setdefault(path, {})
            d[path].update(value)
        else:
            raise ValueError(f"{key}: name a field as section.name (e.g. reaching.k01) "
                             f"or give a section as a dict")
    return d


def scenario(spec, **overrides):
    """The scenario as a dict, with the overrides applied and every value checked."""
    text, origin = _text(spec, overrides)
    return json.loads(_core.normalize(text, origin))


class Run:
    """One finished run: `trajectory` (NumPy columns named as trajectory.csv's), `metrics`
    (one dict per joint), `status` ("finished", "diverged"), `message`, `steps`, `time`."""

    def __init__(self, report):
        self.trajectory = report.pop("trajectory", None)
        self.metrics = report.pop("metrics")
        self.__dict__.update(report)

    def dataframe(self):
        """The trajectory as a pandas DataFrame (pandas needed)."""
        import pandas
        return pandas.DataFrame(self.trajectory)

    def __repr__(self):
        rms = ", ".join(f"{m['rmsError']:.4g}" for m in self.metrics)
        return f"<slidingarm.Run {self.controller} {self.status} t={self.time:g} s RMS e=({rms}) rad>"


def _text(spec, overrides):
    d, origin = _base(spec)
    return json.dumps(_apply(d, overrides)), origin


def run(spec, **overrides):
    """Runs the scenario once, as `slidingarm run` does; returns a Run."""
    text, origin = _text(spec, overrides)
    return Run(_core.run(text, origin))


# comparison.csv's figures, before and after its note column.
_BEFORE_NOTE = ("rmsError", "maxErrorAfter", "settlingTime", "chattering", "maxTorque", "torqueEnergy")
_AFTER_NOTE = ("steadyRms", "iae")


def compare(spec, controllers="all", jobs=0, **overrides):
    """Every listed law on the same scenario, in parallel, as `slidingarm compare` does:
    one record per law and joint with comparison.csv's columns.
    A DataFrame when pandas is installed, else a list of dicts."""
    names = list(CONTROLLERS) if controllers == "all" else (
        controllers.split(",") if isinstance(controllers, str) else list(controllers))
    d, origin = _base(spec)
    _apply(d, overrides)
    texts = []
    for name in names:
        one = json.loads(json.dumps(d))
        one.setdefault("controller", {})["kind"] = name
        texts.append(json.dumps(one))
    records = []
    for r in _core.run_all(texts, origin, jobs):
        note = r["note"]
        for j, m in enumerate(r["metrics"], start=1):
            rec = {"controller": r["controller"], "joint": j, "status": r["status"]}
            for f in _BEFORE_NOTE:
                rec[f] = m[f]
            rec["note"] = note
            for f in _AFTER_NOTE:
                rec[f] = m[f]
            records.append(rec)
    try:
        import pandas
    except ImportError:
        return records
    return pandas.DataFrame.from_records(records)
