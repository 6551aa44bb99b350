#!/usr/bin/python3
"""Speed of `import slidingarm`, in process (a benchmark, not a test: it judges nothing).
    PYTHONPATH=build/ci/python /usr/bin/python3 scripts/bench-python.py [RUNS]
prints the median (and min, max) of RUNS timings (default 7) of
  - a PD law written in Python over 20 s at 1 kHz on the analytic plant (20 000 steps);
  - the same run with the built-in ctc, for scale;
  - compare(":paper-table1") with every built-in law;
  - a sweep of built-in laws (two laws, 3 x 3 points, 20 s runs) on 2 threads, to set
    against `slidingarm sweep` with the same plan and --jobs 2 (time that as a process)."""
import statistics
import sys
import time

import slidingarm

RUNS = int(sys.argv[1]) if len(sys.argv) > 1 else 7


class PD:
    def __init__(self, kp, kd):
        self.kp, self.kd = kp, kd

    def compute(self, t, q, dq, qd, dqd, ddqd):
        return -self.kp * (q - qd) - self.kd * (dq - dqd)


slidingarm.register_law("benchpd", PD, gains={"kp": (1, 1e4, 400.0), "kd": (0.1, 1e3, 40.0)})
ANALYTIC = dict(plant={"kind": "analytic"}, loop={"duration": 20, "rate": 1000})
SWEEP = dict(vary={"uncertainty.percent": (-10, 10, 3), "disturbance.amplitude": (0, 2, 3)},
             controllers="smc,nftsmc", jobs=2)


def timed(name, fn):
    times = []
    for _ in range(RUNS + 1):  # the first is a warm-up
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    times = times[1:]
    print(f"{name:<44} median {statistics.median(times):7.3f} s  "
          f"(min {min(times):.3f}, max {max(times):.3f}, {RUNS} runs)")


timed("Python PD law, 20 s at 1 kHz, analytic", lambda: slidingarm.run(
    ":paper-sine", controller={"kind": "benchpd"}, **ANALYTIC))
timed("built-in ctc, 20 s at 1 kHz, analytic", lambda: slidingarm.run(
    ":paper-sine", controller={"kind": "ctc"}, **ANALYTIC))
timed("compare(':paper-table1')", lambda: slidingarm.compare(":paper-table1"))
timed("sweep 2 laws x 9 points x 20 s, jobs=2", lambda: slidingarm.sweep_csv(":paper-table1", **SWEEP))
