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
import csv
import io
import json
import math
import os

from . import _core

__all__ = ["run", "compare", "sweep", "sweep_csv", "tune", "study", "presets", "scenario", "register_law", "laws", "nominal_model", "Run",
           "CONTROLLERS"]

#: The built-in laws, in the command line's `all` order (the core's registry).
CONTROLLERS = tuple(_core.controllers())


class _Law:
    def __init__(self, name, gains):
        self.name = name
        self.gains = gains  # {gain: (lo, hi, default)}, in the order the law declared them


#: The sections of a scenario file (a law's gains take a section of its own name).
_SECTIONS = frozenset(json.loads(_core.scenario_json(":paper-sine")))

#: The laws registered from Python, by name.
_LAWS = {}


def register_law(name, factory, gains=None, title=None):
    """Registers a control law written in Python under `name`, usable wherever a built-in
    law is: controller={"kind": name} in run, a name in compare's and sweep's controllers.

    factory(**gains) builds the law for each run: an object with
    compute(t, q, dq, qd, dqd, ddqd) -> two torques (N·m), and optionally reset(), called
    when the run starts; or a plain callable, taken as compute. The arguments are NumPy
    arrays of two (rad, rad/s, rad/s²: measured q and dq, the reference qd, dqd, ddqd);
    compute is called once per control step, in time order.

    gains: {"kp": (lo, hi, default), ...}: each gain's range and value; a run sets one as
    a scenario field of a section named after the law ("mypd.kp", mypd__kp=...), a sweep
    varies it and tune searches it, by the rule of a built-in gain: linearly over
    [lo, hi] when hi < 100 lo (or [0, hi ≤ 1]), else on a log scale over three decades
    either side of the default, within [lo, hi].
    A Python law's runs hold the GIL: they run one after another, never in parallel."""
    if not isinstance(name, str) or not name:
        raise ValueError("a law's name is a non-empty string")
    if name in CONTROLLERS:
        raise ValueError(f"law {name}: a built-in law has that name")
    if "." in name or name in _SECTIONS:
        raise ValueError(f"law {name}: its gains' section would be a scenario section's "
                         f"name or path; choose a name without '.' that no section has")
    if not callable(factory):
        raise TypeError(f"law {name}: the factory must be callable")
    table = {}
    for gain, spec in (gains or {}).items():
        try:
            lo, hi, default = (float(x) for x in spec)
        except (TypeError, ValueError):
            raise ValueError(f"{name}.{gain}: give (lo, hi, default), not {spec!r}") from None
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi and lo <= default <= hi):
            raise ValueError(f"{name}.{gain}: need finite lo < hi and lo <= default <= hi, "
                             f"not {spec!r}")
        narrow = (lo > 0 and hi < 100 * lo) or (lo == 0 and hi <= 1)
        if not narrow and default <= 0:
            raise ValueError(f"{name}.{gain}: a range over more than a factor of 100 is "
                             f"searched on a log scale around the default, which must be > 0")
        table[gain] = (lo, hi, default)
    _core.register_law(name, title or name, [(g, *spec) for g, spec in table.items()], factory)
    _LAWS[name] = _Law(name, table)


def nominal_model(spec, **overrides):
    """The exact nominal model of the scenario's arm: .terms(q, dq) gives
    (M̂(q), Ĉ(q, q̇) q̇, Ĝ(q)), as the built-in model-based laws evaluate them."""
    text, origin, _ = _text(spec, overrides)
    return _core.NominalModel(text, origin)


def laws():
    """The laws registered from Python: {name: {gain: (lo, hi, default)}}."""
    return {n: dict(l.gains) for n, l in _LAWS.items()}


def _gains(d):
    """Takes the Python laws' sections out of the scenario dict d; returns the gains of
    the law d runs (empty for a built-in law), every value checked."""
    sections = {n: d.pop(n) for n in list(d) if n in _LAWS}
    kind = d.get("controller", {}).get("kind") if isinstance(d.get("controller"), dict) else None
    values = []
    for n, sec in sections.items():
        law = _LAWS[n]
        if not isinstance(sec, dict):
            raise ValueError(f"{n}: the section of a law's gains is a dict")
        for g, v in sec.items():
            if g not in law.gains:
                known = ", ".join(law.gains) or "none"
                raise ValueError(f"{n}.{g}: unknown field; the gains of {n} are {known}")
            lo, hi, _ = law.gains[g]
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not lo <= v <= hi:
                raise ValueError(f"{n}.{g} = {v!r} is out of range: must be in [{lo:g}, {hi:g}]")
    if kind in _LAWS:
        sec = sections.get(kind, {})
        values = [float(sec.get(g, spec[2])) for g, spec in _LAWS[kind].gains.items()]
    return values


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
    text, origin, _ = _text(spec, overrides)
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
    _apply(d, overrides)
    gains = _gains(d)
    return json.dumps(d), origin, gains


def run(spec, **overrides):
    """Runs the scenario once, as `slidingarm run` does; returns a Run. A law registered
    from Python (register_law) runs as controller={"kind": name}, its gains as name.gain."""
    text, origin, gains = _text(spec, overrides)
    return Run(_core.run(text, origin, gains))


# comparison.csv's figures, before and after its note column.
_BEFORE_NOTE = ("rmsError", "maxErrorAfter", "settlingTime", "chattering", "maxTorque", "torqueEnergy")
_AFTER_NOTE = ("steadyRms", "iae")


def compare(spec, controllers="all", jobs=0, **overrides):
    """Every listed law on the same scenario, in parallel, as `slidingarm compare` does:
    one record per law and joint with comparison.csv's columns. "all" is the built-in laws
    (CONTROLLERS); a law registered from Python is listed by name beside them, e.g.
    controllers=[*slidingarm.CONTROLLERS, "mypd"], and runs after them, holding the GIL.
    A DataFrame when pandas is installed, else a list of dicts."""
    names = list(CONTROLLERS) if controllers == "all" else (
        controllers.split(",") if isinstance(controllers, str) else list(controllers))
    d, origin = _base(spec)
    _apply(d, overrides)
    texts, gains = [], []
    for name in names:
        one = json.loads(json.dumps(d))
        one.setdefault("controller", {})["kind"] = name
        gains.append(_gains(one))
        texts.append(json.dumps(one))
    records = []
    for r in _core.run_all(texts, origin, jobs, gains):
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


def _names(controllers):
    if controllers == "all":
        return list(CONTROLLERS)
    return controllers.split(",") if isinstance(controllers, str) else list(controllers)


def sweep_csv(spec, vary=None, draws=0, spread=None, seed=1, controllers="all", jobs=0,
              **overrides):
    """The sweep as the text of sweep.csv, written by the command line's own writer.
    vary: {field: (FROM, TO, N)}, the grid's axes in order (the last varies fastest), as
    --vary FIELD=FROM:TO:N; or draws=N Monte Carlo points with spread={field: X} (±X
    around the scenario's value) and seed, as --monte-carlo, --spread and --seed.
    controllers: "all" (the built-in laws), or names, Python laws among them; jobs as
    --jobs. A sweep with a Python law runs on one thread (it holds the GIL at each step)."""
    d, origin = _base(spec)
    _apply(d, overrides)
    names = _names(controllers)
    text, gains = _one_own_law(d, names, "sweep")
    q = _core.SweepRequest()
    q.grid = [(f, float(a), float(b), int(n)) for f, (a, b, n) in (vary or {}).items()]
    q.draws = int(draws)
    q.seed = int(seed)
    q.spreads = [(f, float(x)) for f, x in (spread or {}).items()]
    q.controllers = names
    q.jobs = int(jobs)
    return _core.sweep(text, origin, gains, q)


def _one_own_law(d, names, what):
    """The scenario text and the gains of the one Python law among names (or of d's law)."""
    own = [n for n in names if n in _LAWS]
    if len(own) > 1:
        raise ValueError(f"a {what} takes one law registered from Python at a time, not "
                         f"{', '.join(own)}: its gains ride on the scenario")
    with_own = json.loads(json.dumps(d))
    if own:
        with_own.setdefault("controller", {})["kind"] = own[0]
    gains = _gains(with_own)
    _gains(d)
    return json.dumps(d), gains


_SWEEP_TEXT = ("controller", "status", "message")
_SWEEP_WHOLE = ("run", "point", "joint")


def _cell(column, text):
    if column in _SWEEP_TEXT:
        return text
    if column in _SWEEP_WHOLE:
        return int(text)
    return float(text) if text != "" else None


def sweep(spec, vary=None, draws=0, spread=None, seed=1, controllers="all", jobs=0,
          **overrides):
    """A robustness map, as `slidingarm sweep` runs it (see sweep_csv for the arguments):
    one record per run and joint with sweep.csv's columns, numbers as floats (None where
    the file has an empty cell). A DataFrame when pandas is installed, else a list of dicts."""
    text = sweep_csv(spec, vary, draws, spread, seed, controllers, jobs, **overrides)
    rows = csv.reader(io.StringIO(text))
    header = next(rows)
    records = [{c: _cell(c, v) for c, v in zip(header, row)} for row in rows]
    try:
        import pandas
    except ImportError:
        return records
    return pandas.DataFrame.from_records(records, columns=header)


def tune(spec, controllers, budget, train=None, evaluations=2000, seed=1, objective="rms",
         aggregate="mean", jobs=0, **overrides):
    """Tunes each law's gains under the budget, as `slidingarm tune` does (the same
    search, seed and training scenarios): controllers as names, budget as --budget
    ("maxTorque<=25,chattering<=20"), train as --train (a scenario set; the command
    line's default when None), evaluations, seed, objective, aggregate and jobs as their
    options. A law registered from Python is tuned as a built-in law is (its declared
    gains searched; see register_law), one at a time, on one thread. One record per law and evaluation with tuning.csv's columns (the gains by
    their paths, None for another law's); a DataFrame when pandas is installed."""
    d, origin = _base(spec)
    _apply(d, overrides)
    q = _core.TuneRequest()
    q.controllers = _names(controllers)
    text, gains = _one_own_law(d, q.controllers, "tuning")
    if train is not None:
        q.train = train
    q.budget = budget
    q.objective, q.aggregate = objective, aggregate
    q.evaluations, q.seed, q.jobs = int(evaluations), int(seed), int(jobs)
    laws = _core.tune(text, origin, gains, q)
    paths = [p for law in laws for p in law["gains"]]
    paths = list(dict.fromkeys(paths))
    records = []
    for law in laws:
        best = None
        for e in law["evaluations"]:
            rec = {"controller": law["controller"], "evaluation": e["evaluation"],
                   "search": e["search"], "status": e["status"], "objective": e["objective"]}
            for name, v in zip(law["budgets"], e["budget_values"] or [None] * len(law["budgets"])):
                rec[name] = v
            rec["feasible"] = e["feasible"]
            if e["feasible"] and (best is None or e["objective"] < best):
                best = e["objective"]
            rec["bestSoFar"] = best
            own = dict(zip(law["gains"], e["gains"]))
            for p in paths:
                rec[p] = own.get(p)
            rec["note"] = e["note"]
            records.append(rec)
    try:
        import pandas
    except ImportError:
        return records
    return pandas.DataFrame.from_records(records)


def study(spec, controllers="all", quick=False, seeds=None, budget=None, objective=None,
          aggregate=None, envelope=None, validate=None, stress=None, evals_per_gain=None,
          fronts=None, level=None, first_seed=1, draw_seed=1, jobs=0, **overrides):
    """The whole protocol of `slidingarm study` (docs/study.md) on the same core, with the
    same rows: each argument as its option (None keeps the study's default; fronts a list
    of chattering limits or "none"). Built-in laws only. Returns a dict: "verdict" (the
    report's bullets), "laws" (one record per law: places, the seeds' spread, the sets'
    medians and budget held; a DataFrame when pandas is installed), "searches_csv" and
    "scenarios_csv" (the text of searches.csv and scenarios.csv)."""
    d, origin = _base(spec)
    _apply(d, overrides)
    q = _core.StudyRequest()
    q.controllers = [] if controllers == "all" else _names(controllers)
    q.quick = bool(quick)
    q.seeds = int(seeds or 0)
    q.first_seed, q.draw_seed, q.jobs = int(first_seed), int(draw_seed), int(jobs)
    q.budget, q.objective = budget or "", objective or ""
    q.aggregate, q.envelope = aggregate or "", envelope or ""
    q.validate = -1 if validate is None else int(validate)
    q.stress = -1 if stress is None else int(stress)
    q.evals_per_gain = int(evals_per_gain or 0)
    if fronts == "none":
        q.no_fronts = True
    elif fronts is not None:
        q.fronts = [float(c) for c in fronts]
    q.level = float(level or 0.0)
    gains = _gains(d)
    out = _core.study(json.dumps(d), origin, gains, q)
    try:
        import pandas
        out["laws"] = pandas.DataFrame.from_records(out["laws"])
    except ImportError:
        pass
    return out
