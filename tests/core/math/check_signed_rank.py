"""The core's Wilcoxon signed-rank test against scipy.stats.wilcoxon, an independent
implementation: 400 seeded cases of 1 to 150 pairs, with ties, zeros and shifts.
    check_signed_rank.py PROBE     (PROBE: the signed_rank_probe program)
Each case asks scipy for the method the core chose (exact or the normal approximation, no
continuity correction, zeros dropped), after checking the core chose as documented."""
import subprocess
import sys
import warnings

import numpy as np
from scipy import stats

rng = np.random.default_rng(20261219)
cases = []
for k in range(400):
    n = int(rng.integers(1, 151)) if k % 4 else int(rng.integers(1, 51))
    a = rng.normal(0.3 * (k % 3), 1.0, n)
    b = rng.normal(0.0, 1.0, n)
    if k % 5 == 1:  # ties: values on a coarse grid
        a, b = np.round(a, 1), np.round(b, 1)
    if k % 7 == 2 and n > 2:  # zeros: some pairs equal
        b[: n // 3] = a[: n // 3]
    if np.all(a == b):
        b[0] = a[0] + 1.0
    cases.append((a, b))

text = "".join(" ".join(repr(float(v)) for v in a) + ";" + " ".join(repr(float(v)) for v in b)
               + "\n" for a, b in cases)
out = subprocess.run([sys.argv[1]], input=text, capture_output=True, text=True, check=True)
rows = out.stdout.split("\n")[:-1]
assert len(rows) == len(cases), f"{len(rows)} results for {len(cases)} cases"

failures = 0
methods = {"exact": 0, "normal": 0}
for k, ((a, b), row) in enumerate(zip(cases, rows)):
    n, wplus, wminus, statistic, p, method = row.split()
    keep = a != b
    d = (a - b)[keep]
    ties = len(np.unique(np.abs(d))) < len(d)
    want = "exact" if len(d) <= 50 and not ties else "normal"
    methods[method] += 1
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "sample size too small for normal approximation"
        ref = stats.wilcoxon(a[keep], b[keep], zero_method="wilcox", correction=False,
                             method="exact" if method == "exact" else "approx")
    ok = (method == want and int(n) == len(d) and float(statistic) == ref.statistic
          and abs(float(p) - ref.pvalue) <= 1e-12 * max(ref.pvalue, 1e-300) + 1e-15)
    if not ok:
        failures += 1
        print(f"case {k}: n {n} method {method} (want {want}) statistic {statistic} p {p}; "
              f"scipy statistic {ref.statistic} p {ref.pvalue}")
print(f"{len(cases)} cases ({methods['exact']} exact, {methods['normal']} normal), "
      f"{failures} differ from scipy {__import__('scipy').__version__}")
sys.exit(1 if failures else 0)
