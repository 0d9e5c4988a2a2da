#!/usr/bin/env python3
"""The headline numbers of a study folder (what `evoball study` wrote), as the markdown table of
docs/results/README.md: per condition level, over all the study's controllers, the successes and
the mean fitness with 95% intervals, and against the reference (the study's first condition) the
paired gap with its 95% interval and the controllers whose fitness differs after Holm.

Pooled over a fixed set of controllers: the mean is the mean of the controllers' cell means
(every cell has the same trials), and its interval is mean +- 1.96 SE with the stratified
SE = sqrt(sum_c s_c^2 / n_c) / C (C controllers, s_c the sd of controller c's trials, n_c their
count): the uncertainty of the trials, for these controllers, not of a population of
controllers. The gap pairs each trial with the reference's trial of the same controller and
seed (the study's common random numbers) and does the same on the per-trial differences.
Success counts are out of every trial of the level; a rate's interval is clipped to [0, 1]. Welch per controller (Holm over the
controllers) comes from summary.json.

usage: digest.py STUDY_FOLDER [--split K]
  --split K: also the gap in K sub-samples by repeat index (repeats 0..R/K-1, ...), each an
  independent replicate of a study with R/K repeats (disjoint trial seeds, every start).
"""
import csv
import json
import math
import os
import sys


def Stratified(groups):
    """(mean, lo, hi) of the mean of the group means, stratified normal interval."""
    means = [sum(g) / len(g) for g in groups]
    var = 0.0
    for g, m in zip(groups, means):
        if len(g) > 1:
            var += sum((x - m) ** 2 for x in g) / (len(g) - 1) / len(g)
    mean = sum(means) / len(means)
    half = 1.96 * math.sqrt(var) / len(groups)
    return mean, mean - half, mean + half


def Fmt(t, digits, lo=-math.inf, hi=math.inf):
    """mean [lo, hi], the interval clipped to [lo, hi] (a rate's to [0, 1])."""
    return f"{t[0]:.{digits}f} [{max(lo, t[1]):.{digits}f}, {min(hi, t[2]):.{digits}f}]"


def Level(row, factors):
    return row["condition"] + "".join(f" {k}={row[k]}" for k in factors if row[k] != "")


def main(argv):
    if len(argv) not in (2, 4):
        sys.exit(__doc__)
    folder = argv[1]
    split = int(argv[3]) if len(argv) == 4 and argv[2] == "--split" else 1
    summary = json.load(open(os.path.join(folder, "summary.json")))
    factors = [f["key"] for f in summary.get("factors", [])]
    trials = {}  # level -> controller -> trial -> (seed, fitness, success, repeat)
    order = []
    with open(os.path.join(folder, "trials.csv"), newline="") as f:
        for r in csv.DictReader(f):
            level = Level(r, factors)
            if level not in trials:
                trials[level] = {}
                order.append(level)
            trials[level].setdefault(r["controller"], {})[int(r["trial"])] = (
                r["seed"], float(r["fitness"]), int(float(r["success"])), int(r["repeat"]))
    reference = order[0]
    holm = {}
    for comp in summary["comparisons"]:
        if comp["reference"]["level"] != 0:
            continue
        other = comp["other"]["condition"]
        rows = comp["metrics"]["fitness"]["controllers"]
        better = sum(1 for c in rows if c["welch_p_holm"] is not None and
                     c["welch_p_holm"] < 0.05 and c["difference"] > 0)
        worse = sum(1 for c in rows if c["welch_p_holm"] is not None and
                    c["welch_p_holm"] < 0.05 and c["difference"] < 0)
        holm.setdefault(other, f"{better} higher, {worse} lower of {len(rows)}")

    print(f"| condition | successes | success rate [95%] | fitness [95%] | "
          f"gap in success rate against `{reference}` [95%] | fitness gap [95%] | "
          f"controllers differing (fitness, Welch, Holm 5%) |")
    print("|---|---|---|---|---|---|---|")

    def Rows(label, keep):
        for level in order:
            ctrl = trials[level]
            fit = [[v[1] for t, v in sorted(c.items()) if keep(v)] for c in ctrl.values()]
            suc = [[v[2] for t, v in sorted(c.items()) if keep(v)] for c in ctrl.values()]
            k, n = sum(map(sum, suc)), sum(map(len, suc))
            cells = [f"{label}`{level}`", f"{k}/{n}", Fmt(Stratified(suc), 3, 0.0, 1.0),
                     Fmt(Stratified(fit), 1)]
            if level == reference:
                cells += ["(reference)", "", ""]
            else:
                ref = trials[reference]
                dfit, dsuc = [], []
                for name, c in ctrl.items():
                    pairs = [(v, ref[name][t]) for t, v in sorted(c.items()) if keep(v)]
                    assert all(a[0] == b[0] for a, b in pairs), "trial seeds differ"
                    dfit.append([a[1] - b[1] for a, b in pairs])
                    dsuc.append([a[2] - b[2] for a, b in pairs])
                cond = level.split(" ")[0]
                cells += [Fmt(Stratified(dsuc), 3, -1.0, 1.0), Fmt(Stratified(dfit), 1),
                          holm.get(cond, "") if label == "" else ""]
            print("| " + " | ".join(cells) + " |")

    Rows("", lambda v: True)
    if split > 1:
        repeats = summary["repeats"]
        size = repeats // split
        for k in range(split):
            Rows(f"repeats {k * size}-{(k + 1) * size - 1}: ",
                 lambda v, k=k: k * size <= v[3] < (k + 1) * size)


if __name__ == "__main__":
    main(sys.argv)
