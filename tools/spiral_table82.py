#!/usr/bin/env python3
"""Table 8.2 from a study folder of configs/studies/spiralling_table_8_2.yaml: per controller and
backend the spins per ball revolution and the control steps per ball revolution (mean +- sd over
the long trials), the revolutions the trials reached, and the thesis's Z-test of lut against
bullet (two-sample, z = (m_bullet - m_lut) / sqrt(s_lut^2 / n_lut + s_bullet^2 / n_bullet),
two-sided normal p), for each controller and for the trials of the spirallers pooled.

A spiraller is a controller that visits all sectors within T in at least half of its `check`
trials (the shipped success criterion, docs/experiments.md). A long trial counts when it
reached at least --min-revolutions ball revolutions (default 10, the revolutions the thesis
timed).

    tools/spiral_table82.py runs/spiralling_table_8_2 -o table82.md
"""

import argparse
import csv
import math
import os
import re
import shutil
from collections import defaultdict

from spiral_ablation import export_study, first_spiraller, median  # tools/: the same definitions


def mean_sd(xs):
    n = len(xs)
    if n == 0:
        return float("nan"), float("nan")
    m = sum(xs) / n
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1)) if n > 1 else float("nan")
    return m, sd


def z_test(a, b):
    (ma, sa), (mb, sb) = mean_sd(a), mean_sd(b)
    if len(a) < 2 or len(b) < 2:
        return float("nan"), float("nan")
    se = math.sqrt(sa * sa / len(a) + sb * sb / len(b))
    if se == 0:
        return float("nan"), float("nan")
    z = (mb - ma) / se
    return z, math.erfc(abs(z) / math.sqrt(2))


def natural(name):
    """Sort key: runs/shipped/s2 before runs/shipped/s10."""
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", name)]


def short(name):
    return os.path.basename(os.path.dirname(name)) + "/" + os.path.basename(name) if (
        name.endswith("best.sexpr")) else os.path.basename(name)


def evolution_lines(study, controllers):
    """The evaluations to each evolved run's first in-sample spiraller (spiral_ablation.py's
    definition: the evolution's best so far in log.txt reaches 100), when the study folder still
    has the runs' log.txt (an exported study has not)."""
    found = []
    for c in controllers:
        stats = os.path.join(study, os.path.dirname(c), "stats.csv")
        if not c.startswith("runs/") or not os.path.exists(
                os.path.join(os.path.dirname(stats), "log.txt")):
            continue
        with open(stats) as f:
            generations = sum(1 for _ in f) - 2  # header and generation 0
        (evaluations, event), _, _, _ = first_spiraller(stats, generations)
        found.append((short(c), evaluations, event))
    if not found:
        return []
    events = [e for _, e, ok in found if ok]
    lines = ["", "Evaluations to each run's first in-sample spiraller (the evolution's best so far "
             "reaches a training fitness of 100; `+`: none within the run):", "",
             ", ".join(f"`{n}` {e:,}{'' if ok else '+'}" for n, e, ok in found), ""]
    lines.append(f"{len(events)} of {len(found)} runs; "
                 + (f"median {median(events):,.0f}, range {min(events):,}-{max(events):,}"
                    if len(events) == len(found) else "censored runs: see the list"))
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("study", help="the study folder")
    ap.add_argument("--min-revolutions", type=float, default=10.0)
    ap.add_argument("-o", "--out", help="also write the tables here")
    ap.add_argument("--figure", help="write the table as a bar chart (PNG) here")
    ap.add_argument("--export", help="copy the light study files (and the controllers) here")
    args = ap.parse_args()
    rows = list(csv.DictReader(open(os.path.join(args.study, "trials.csv"))))
    check = defaultdict(lambda: [0, 0])
    data = defaultdict(lambda: defaultdict(list))  # (controller, condition) -> metric -> values
    for r in rows:
        c = r["controller"]
        if r["condition"] == "check":
            check[c][0] += float(r["success"]) == 1.0
            check[c][1] += 1
            continue
        d = data[(c, r["condition"])]
        d["revolutions"].append(float(r["ball_revolutions"]))
        d["steps"].append(float(r["steps"]))
        if float(r["ball_revolutions"]) >= args.min_revolutions:
            d["spins_per_revolution"].append(float(r["spins_per_revolution"]))
            d["steps_per_revolution"].append(float(r["steps_per_revolution"]))
    controllers = sorted(check, key=natural)
    spirallers = [c for c in controllers if 2 * check[c][0] >= check[c][1]]

    def fmt(xs, digits=1):
        m, sd = mean_sd(xs)
        return "-" if not xs else f"{m:.{digits}f} ± {sd:.{digits}f}" if len(xs) > 1 else (
            f"{m:.{digits}f}")

    out = ["| controller | spiraller (check: all sectors in 200 steps) | backend | trials "
           f"(>= {args.min_revolutions:g} rev / all) | steps run, median | ball revolutions, "
           "median (min-max) | spins per revolution | steps per revolution |",
           "|---|---|---|---|---|---|---|---|"]
    for c in controllers:
        for cond in ("lut", "bullet"):
            d = data[(c, cond)]
            revs = sorted(d["revolutions"])
            steps = sorted(d["steps"])
            out.append(
                f"| `{short(c)}` | {'yes' if c in spirallers else 'no'} ({check[c][0]}/"
                f"{check[c][1]}) | {cond} | {len(d['spins_per_revolution'])}/{len(revs)} | "
                f"{steps[len(steps) // 2]:.0f} | {revs[len(revs) // 2]:.1f} "
                f"({revs[0]:.1f}-{revs[-1]:.1f}) | {fmt(d['spins_per_revolution'])} | "
                f"{fmt(d['steps_per_revolution'], 0)} |")
    out += ["", "Z-test, bullet against lut (two-sided):", "",
            "| controller | spins per revolution: z, p | steps per revolution: z, p |",
            "|---|---|---|"]
    pooled = defaultdict(lambda: defaultdict(list))
    for c in controllers:
        cells = []
        for metric in ("spins_per_revolution", "steps_per_revolution"):
            a, b = data[(c, "lut")][metric], data[(c, "bullet")][metric]
            if c in spirallers:
                pooled["lut"][metric] += a
                pooled["bullet"][metric] += b
            z, p = z_test(a, b)
            cells.append("-" if math.isnan(z) else f"{z:.2f}, {p:.2g}")
        out.append(f"| `{short(c)}` | {cells[0]} | {cells[1]} |")
    cells = []
    for metric in ("spins_per_revolution", "steps_per_revolution"):
        z, p = z_test(pooled["lut"][metric], pooled["bullet"][metric])
        cells.append("-" if math.isnan(z) else f"{z:.2f}, {p:.2g}")
    out.append(f"| spirallers pooled ({len(spirallers)}) | {cells[0]} | {cells[1]} |")
    out += ["", "The spirallers pooled (trials with at least "
            f"{args.min_revolutions:g} revolution), beside the thesis's table 8.2:", "",
            "| | lut | bullet | thesis: in simulation | thesis: in reality |", "|---|---|---|---|---|",
            f"| spins per ball revolution | {fmt(pooled['lut']['spins_per_revolution'])} | "
            f"{fmt(pooled['bullet']['spins_per_revolution'])} | 19 | 10 ± 1 |",
            f"| time steps per ball revolution | {fmt(pooled['lut']['steps_per_revolution'], 0)} | "
            f"{fmt(pooled['bullet']['steps_per_revolution'], 0)} | 326 | 230 ± 40 |"]
    out += evolution_lines(args.study, controllers)
    text = "\n".join(out) + "\n"
    print(text)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
    if args.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 2, figsize=(max(10, 0.7 * len(spirallers) + 4), 4.2))
        names = [short(c) for c in spirallers] + ["thesis"]
        for ax, metric, thesis, label in (
                (axes[0], "spins_per_revolution", (19, 10, 1), "spins per ball revolution"),
                (axes[1], "steps_per_revolution", (326, 230, 40), "control steps per revolution")):
            for k, cond in enumerate(("lut", "bullet")):
                ms = [mean_sd(data[(c, cond)][metric]) for c in spirallers]
                xs = [i + (k - 0.5) * 0.36 for i in range(len(spirallers))]
                ax.bar(xs, [m for m, _ in ms], 0.36, yerr=[0 if math.isnan(sd) else sd
                                                           for _, sd in ms],
                       label=cond if k == 0 else "bullet", color=("C0", "C1")[k], capsize=3)
            i = len(spirallers)
            ax.bar([i - 0.18], [thesis[0]], 0.36, color="C0", hatch="//", alpha=0.6,
                   label="thesis: simulation")
            ax.bar([i + 0.18], [thesis[1]], 0.36, yerr=[thesis[2]], color="C1", hatch="//",
                   alpha=0.6, capsize=3, label="thesis: reality")
            ax.set_xticks(range(len(names)))
            ax.set_xticklabels(names, fontsize=7, rotation=45, ha="right")
            ax.set_ylabel(label)
        axes[0].legend(fontsize=7)
        fig.suptitle(f"table 8.2: trials with >= {args.min_revolutions:g} revolutions, mean +- sd")
        fig.tight_layout()
        fig.savefig(args.figure, dpi=110)
    if args.export:
        export_study(args.study, os.path.join(args.export, "study"))
        os.makedirs(os.path.join(args.export, "controllers"), exist_ok=True)
        for c in controllers:
            path = os.path.join(args.study, c) if c.startswith("runs/") else c
            name = (c.replace("runs/", "").replace("/best.sexpr", ".sexpr").replace("/", "-")
                    if c.startswith("runs/") else os.path.basename(c))
            shutil.copyfile(path, os.path.join(args.export, "controllers", name))


if __name__ == "__main__":
    main()
