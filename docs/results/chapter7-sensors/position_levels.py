#!/usr/bin/python3
"""Thesis 7.1.2, figure 7.4: the ball-position sensor "could essentially make a ternary
classification of position". How many output levels do the evolved position sensors resolve?

For each position sensor given: its raw output on the test split's images with a ball and no
goal (sensor_eval.py, which reproduces evoball's test score exactly), as ranks scaled to 0..1.
The images are sorted by the ball's true position and cut into 40 equal-count bins; the best
step function of position with k levels (k contiguous groups of bins, each at its mean rank;
found by dynamic programming) explains R^2(k) of the ranks' variance, and the 40 bins
themselves R^2(40), the ceiling of any function of position at that resolution. The share
R^2(3) / R^2(40) is 1 for a sensor with three output levels and 1 - 1/9 = 0.889 for one whose
output grows evenly with position (a k-level step fit to a linear response leaves 1/k^2 of its
variance). Prints, per sensor, its test score, the number of distinct raw outputs, R^2(k) for
k = 2..6 and 40, and R^2(3) / R^2(40); then the medians.

usage: position_levels.py DATASET SENSOR.yaml ...
"""
import os
import statistics
import sys

import numpy as np
from scipy import stats

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sensor_eval  # noqa: E402

BINS = 40
KS = [2, 3, 4, 5, 6]


def Levels(position, output):
    """[R^2(k) for k = 1..BINS] of step functions of position fitted to output."""
    order = np.argsort(position, kind="stable")
    y = output[order]
    cuts = np.linspace(0, len(y), BINS + 1).astype(int)
    n = np.array([cuts[i + 1] - cuts[i] for i in range(BINS)], dtype=float)
    s = np.array([y[cuts[i]:cuts[i + 1]].sum() for i in range(BINS)])
    q = np.array([(y[cuts[i]:cuts[i + 1]] ** 2).sum() for i in range(BINS)])
    cn, cs, cq = (np.concatenate([[0], np.cumsum(a)]) for a in (n, s, q))

    def Sse(a, b):  # bins a..b-1 as one group
        m = cn[b] - cn[a]
        return (cq[b] - cq[a]) - (cs[b] - cs[a]) ** 2 / m

    sst = ((y - y.mean()) ** 2).sum()
    best = [[np.inf] * (BINS + 1) for _ in range(BINS + 1)]
    best[0][0] = 0.0
    for k in range(1, BINS + 1):
        for b in range(k, BINS + 1):
            best[k][b] = min(best[k - 1][a] + Sse(a, b) for a in range(k - 1, b))
    return [1.0 - best[k][BINS] / sst for k in range(1, BINS + 1)]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    dataset, sensors = sys.argv[1], sys.argv[2:]
    print("| sensor | test score | distinct outputs | " + " | ".join(f"R^2({k})" for k in KS)
          + f" | R^2({BINS}) | R^2(3) / R^2({BINS}) |")
    print("|---|---|---|" + "---|" * len(KS) + "---|---|")
    rows = []
    for path in sensors:
        sensor = sensor_eval.Load(path)
        labels, grey = sensor_eval.Split(dataset, "test", sensor["language"]["pixels"])
        raw = sensor_eval.Raw(sensor, grey)
        keep = [i for i, r in enumerate(labels)
                if r["ball_present"] == "1" and r["goal_present"] == "0"]
        position = np.array([float(labels[i]["ball_position"]) for i in keep])
        output = stats.rankdata(raw[keep].astype(np.float64)) / len(keep)
        r2 = Levels(position, output)
        share = r2[2] / r2[-1]
        score = sensor_eval.Score(sensor, labels, raw)
        rows.append((score, len(np.unique(raw[keep])), [r2[k - 1] for k in KS], r2[-1], share))
        print(f"| `{path}` | {score:.4f} | {rows[-1][1]} | "
              + " | ".join(f"{x:.3f}" for x in rows[-1][2]) + f" | {r2[-1]:.3f} | "
              f"{share:.3f} |")
    med = [statistics.median(r[2][i] for r in rows) for i in range(len(KS))]
    print(f"| median | {statistics.median(r[0] for r in rows):.4f} | "
          f"{statistics.median(r[1] for r in rows):g} | " + " | ".join(f"{x:.3f}" for x in med)
          + f" | {statistics.median(r[3] for r in rows):.3f} | "
          f"{statistics.median(r[4] for r in rows):.3f} |")


if __name__ == "__main__":
    main()
