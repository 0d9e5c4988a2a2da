#!/usr/bin/python3
"""Step 1's table of README.md: the limited spirallers on held-out trials, and how often a run
evolves a spiraller with and without the turn limit.

Reads spiralling/cells.csv (configs/studies/spiralling_turn_limit.yaml: 60 held-out trials per
controller, conditions `limited` and `free`) and prints one row per controller: trials visiting
all 8 sectors, mean fitness with the study's 95% bootstrap interval and mean turn rate, under the
limit and without it. Then, per run, whether its best-of-run is a spiraller (all sectors in at
least 30 of the 60 trials: the shipped criterion, docs/experiments.md), under the limit for the
limited runs and for the unlimited runs of ../spiralling-search/table-8-2/study/cells.csv
(condition `check`, the same criterion on that study's held-out trials), each with its exact
(Clopper-Pearson) 95% interval, and Fisher's exact test of the two proportions.

Usage: limited_table.py [FOLDER]     # FOLDER: docs/results/blur-turn-limit
"""

import csv
import math
import pathlib
import sys


def Cells(path):
    """(controller, condition) -> row of cells.csv."""
    with open(path, newline="") as f:
        return {(r["controller"], r["condition"]): r for r in csv.DictReader(f)}


def BinomialCdf(k, n, p):
    """P(X <= k) for X ~ Binomial(n, p)."""
    return sum(math.comb(n, i) * p**i * (1 - p) ** (n - i) for i in range(k + 1))


def ClopperPearson(k, n, alpha=0.05):
    """Exact two-sided interval of a binomial proportion k / n."""

    def Solve(f, target):  # f increasing in p on [0, 1]
        lo, hi = 0.0, 1.0
        for _ in range(100):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if f(mid) < target else (lo, mid)
        return 0.5 * (lo + hi)

    lower = 0.0 if k == 0 else Solve(lambda p: 1 - BinomialCdf(k - 1, n, p), alpha / 2)
    upper = 1.0 if k == n else Solve(lambda p: 1 - BinomialCdf(k, n, p), 1 - alpha / 2)
    return lower, upper


def Fisher(a, n1, b, n2):
    """Two-sided Fisher exact p of a / n1 against b / n2 (tables as likely or less)."""
    total, k = n1 + n2, a + b

    def P(x):
        return math.comb(k, x) * math.comb(total - k, n1 - x) / math.comb(total, n1)

    observed = P(a)
    return sum(P(x) for x in range(max(0, k - n2), min(k, n1) + 1)
               if P(x) <= observed * (1 + 1e-9))


def Name(controller):
    return controller.replace("runs/spiral_limited/", "limited ").replace("/best.sexpr", "")


def Main():
    folder = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent)
    cells = Cells(folder / "spiralling/cells.csv")
    controllers = list(dict.fromkeys(c for c, _ in cells))
    print("| controller | held-out trials visiting all 8 sectors, limited | mean fitness, limited "
          "[95%] | mean turn rate, limited, degrees/s | all sectors, free | mean fitness, free "
          "[95%] | mean turn rate, free |")
    print("|---|---|---|---|---|---|---|")
    for c in controllers:
        row = []
        for condition in ("limited", "free"):
            r = cells[(c, condition)]
            n = int(r["trials"])
            ok = round(float(r["success_mean"]) * n)
            row.append(f"{ok}/{n} | {float(r['fitness_mean']):.1f} [{float(r['fitness_ci_lo']):.1f}, "
                       f"{float(r['fitness_ci_hi']):.1f}] | {float(r['turn_rate_dps_mean']):.1f}")
        print(f"| `{Name(c)}` | {row[0]} | {row[1]} |")

    def Spirallers(table, condition, prefix):
        runs = [r for (c, k), r in table.items() if k == condition and c.startswith(prefix)]
        return sum(2 * round(float(r["success_mean"]) * int(r["trials"])) >= int(r["trials"])
                   for r in runs), len(runs)

    limited = Spirallers(cells, "limited", "runs/")
    free = Spirallers(Cells(folder / "../spiralling-search/table-8-2/study/cells.csv"), "check",
                      "runs/")
    print()
    print("| runs of the shipped spiralling config | best-of-runs that are spirallers | share "
          "[95% exact] |")
    print("|---|---|---|")
    for label, (k, n) in (("limit 45 degrees/s (spiralling_turn_limit.yaml, tested limited)",
                           limited),
                          ("no limit (spiralling_table_8_2.yaml, `check`)", free)):
        lo, hi = ClopperPearson(k, n)
        print(f"| {label} | {k}/{n} | {k / n:.3f} [{lo:.3f}, {hi:.3f}] |")
    print()
    print(f"Fisher's exact test, limited against no limit: p = "
          f"{Fisher(limited[0], limited[1], free[0], free[1]):.2g}")
    return 0


if __name__ == "__main__":
    sys.exit(Main())
