#!/usr/bin/python3
"""Figure 8.12 the thesis's way (docs/results/fig-8-12/README.md): from the two studies'
evolve runs and held-out trials, draws the fitness curves of the four GP cells (hierarchy and
monolithic controller, each at 40 x 40 and 400 x 100) and prints the README's tables.

  fig812.py HIER_STUDY_DIR MONO_STUDY_DIR [-o fitness.png] [--export DEST]

--export DEST copies both study folders into DEST/study-hierarchical/ and DEST/study-monolithic/
without their bulky files (tools/spiral_ablation.py's export_study: the summaries, trials.csv,
the resolved configs, every run's best.sexpr and stats.csv; here also each run's log.txt and
best_trials.csv) and every best-of-run into DEST/controllers/<block>-s<seed>.sexpr.

Each study folder is what `evoball study` wrote for configs/studies/fig_8_12_hierarchical.yaml
and fig_8_12_monolithic.yaml (or its copy here: study-hierarchical/, study-monolithic/): the
run folders runs/<block>/s<seed>/ (stats.csv, log.txt) and trials.csv.

- Curves: the `best` column of every run's stats.csv (the population's best training fitness,
  each on its own evaluation trials: in-sample) against the run's cumulative `evaluations` and
  against generation; thin lines per seed, a bold line for the mean over seeds (drawn at the
  mean cumulative evaluation count of each generation).
- Goal levels from equation 8.4 (fitness = 0.5 (T - t_termination) + 0.5 T (1 - D), T = 500,
  combination `mean` over the 6 training trials): a trial without a goal has t_termination = T
  and D > 0 (the robot's centre never reaches the goal's centre), so it scores below 0.5 T =
  250; a trial with a goal scores below T = 500. A mean of at least (250 k + 1250) / 6 over the
  6 trials is therefore only possible with k goals or more: 250 (k = 1), 333.3 (k = 3), 458.3
  (k = 6). Evaluations to a level: the cumulative `evaluations` of stats.csv up to and including
  the first generation whose best reaches it (pixel-vs-virtual/summarise.py's evolve_run); a run
  that never does is censored at its total; the median over seeds is the Kaplan-Meier median
  (tools/spiral_ablation.py's km_median; "> budget" when more than half are censored).
- Held out: per block and condition, the goals of all its controllers' study trials, with a
  95% percentile bootstrap over the controllers (tools/plot_blur.py's pooled_interval: each
  resample draws the block's controllers with replacement and pools their trials), and the
  differences between blocks with the same resampling on each side.
"""

import argparse
import csv
import math
import os
import random
import shutil
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "tools"))
sys.path.insert(0, os.path.join(HERE, "..", "pixel-vs-virtual"))
sys.path.insert(0, os.path.join(HERE, ".."))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from per_start_goals import starts  # noqa: E402
from plot_blur import pooled_interval  # noqa: E402
from spiral_ablation import export_study, km_median  # noqa: E402
from summarise_push import run_row  # noqa: E402

T = 500
STARTS = 6
LEVELS = [(k, (250.0 * k + 1250.0) / STARTS) for k in (1, 3, 6)]
CELLS = [  # (block, label, colour, line style)
    ("hier-40x40", "hierarchy 40 x 40", "tab:blue", "--"),
    ("hier-400x100", "hierarchy 400 x 100", "tab:blue", "-"),
    ("mono-40x40", "monolithic 40 x 40", "tab:red", "--"),
    ("mono-400x100", "monolithic 400 x 100", "tab:red", "-"),
]
REPLICATES = 2000
CONFIG = os.path.join(HERE, "..", "..", "..", "configs", "push_to_goal_monolithic.yaml")


def seeds_of(study, block):
    folder = os.path.join(study, "runs", block)
    if not os.path.isdir(folder):
        sys.exit(f"fig812.py: {folder}: no such evolve block")
    return sorted(int(d[1:]) for d in os.listdir(folder) if d.startswith("s") and d[1:].isdigit())


def curve(run):
    """(generations, cumulative evaluations, best) of a run's stats.csv."""
    gens, evals, best, total = [], [], [], 0
    with open(os.path.join(run, "stats.csv"), newline="") as f:
        for r in csv.DictReader(f):
            total += int(r["evaluations"])
            gens.append(int(r["generation"]))
            evals.append(total)
            best.append(float(r["best"]))
    return gens, evals, best


def study_of(block, studies):
    return studies[0] if block.startswith("hier") else studies[1]


def draw(studies, out):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8), sharey=True)
    for block, label, colour, style in CELLS:
        study = study_of(block, studies)
        curves = [curve(os.path.join(study, "runs", block, f"s{s}"))
                  for s in seeds_of(study, block)]
        n = min(len(c[0]) for c in curves)
        mean_best = [statistics.fmean(c[2][i] for c in curves) for i in range(n)]
        mean_evals = [statistics.fmean(c[1][i] for c in curves) for i in range(n)]
        for gens, evals, best in curves:
            axes[0].plot(evals, best, color=colour, linestyle=style, alpha=0.18, linewidth=0.8)
            axes[1].plot(gens, best, color=colour, linestyle=style, alpha=0.18, linewidth=0.8)
        name = f"{label} (mean of {len(curves)} seeds)"
        axes[0].plot(mean_evals, mean_best, color=colour, linestyle=style, linewidth=2.2,
                     label=name)
        axes[1].plot(range(n), mean_best, color=colour, linestyle=style, linewidth=2.2,
                     label=name)
    axes[0].set_xscale("log")
    for ax in axes:
        for k, level in LEVELS[:2]:
            ax.axhline(level, color="grey", linewidth=0.8, linestyle=":")
            ax.text(0.01, level - 3, f"best >= {level:.1f}: >= {k} of 6 training trials scored",
                    transform=ax.get_yaxis_transform(), fontsize=7, color="grey", va="top")
        ax.grid(alpha=0.3)
    axes[0].set_xlabel("evaluations (cumulative, each 6 trials of T = 500 steps)")
    axes[1].set_xlabel("generation")
    axes[0].set_ylabel("best training fitness (in-sample, eq. 8.4)")
    axes[0].set_ylim(150, 500)
    axes[1].legend(fontsize=8, loc="lower right")
    fig.suptitle("Push-to-goal on lut, monolithic and hierarchical controller at both GP sizes: "
                 "best fitness (thin: seeds)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}", file=sys.stderr)


def held_out(studies):
    """block -> condition -> controller -> (goals, trials, fitness sum, steps to each goal)."""
    out = {}
    for study in studies:
        with open(os.path.join(study, "trials.csv"), newline="") as f:
            for r in csv.DictReader(f):
                block = r["controller"].split("/")[1]
                per = out.setdefault(block, {}).setdefault(r["condition"], {})
                g, t, fit, steps = per.get(r["controller"], (0, 0, 0.0, []))
                scored = int(float(r["success"]))
                if scored:
                    steps = steps + [float(r["steps_to_score"])]
                per[r["controller"]] = (g + scored, t + 1, fit + float(r["fitness"]), steps)
    return out


def difference_interval(a, b, rng):
    """95% percentile bootstrap of pooled mean(b) - pooled mean(a) over (sum, count) pairs per
    controller, the controllers resampled with replacement on each side."""
    diffs = []
    for _ in range(REPLICATES):
        means = []
        for side in (a, b):
            s = t = 0
            for _ in side:
                v, n = side[rng.randrange(len(side))]
                s += v
                t += n
            means.append(s / t)
        diffs.append(means[1] - means[0])
    diffs.sort()
    return diffs[int(0.025 * (REPLICATES - 1))], diffs[int(math.ceil(0.975 * (REPLICATES - 1)))]


def export(studies, dest):
    for side, study in zip(("hierarchical", "monolithic"), studies):
        target = os.path.join(dest, f"study-{side}")
        export_study(study, target)
        for block in sorted(os.listdir(os.path.join(study, "runs"))):
            if not os.path.isdir(os.path.join(study, "runs", block)):
                continue
            for s in seeds_of(study, block):
                run = os.path.join("runs", block, f"s{s}")
                for name in ("log.txt", "best_trials.csv"):
                    shutil.copyfile(os.path.join(study, run, name),
                                    os.path.join(target, run, name))
                os.makedirs(os.path.join(dest, "controllers"), exist_ok=True)
                shutil.copyfile(os.path.join(study, run, "best.sexpr"),
                                os.path.join(dest, "controllers", f"{block}-s{s}.sexpr"))


def fmt_evals(x):
    return "> budget" if x is None else f"{x:,}"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("hierarchical")
    p.add_argument("monolithic")
    p.add_argument("-o", "--out", default=os.path.join(HERE, "fitness.png"))
    p.add_argument("--export", metavar="DEST")
    a = p.parse_args()
    studies = [a.hierarchical, a.monolithic]
    if a.export:
        export(studies, a.export)
    draw(studies, a.out)

    rows = {}  # block -> list of per-run dicts
    for block, *_ in CELLS:
        study = study_of(block, studies)
        for s in seeds_of(study, block):
            run = os.path.join(study, "runs", block, f"s{s}")
            gens, _, best = curve(run)
            r = {"seed": s, "gen0": best[0], "final": best[-1], "gens": gens[-1]}
            for k, level in LEVELS:
                reach = run_row(run, level)
                r[k] = reach["evals_to_reach"]
                r["evals"] = reach["evals_total"]
            rows.setdefault(block, []).append(r)

    print("### Convergence, in-sample (the `best` of stats.csv, on the runs' own training trials)")
    print()
    print("| cell | runs | evaluations per run (median) | generation-0 best: mean (min-max) | "
          "final best: mean (min-max) | gain (final - generation 0): mean (min-max) | "
          "runs whose generation-0 best is within 5% of their final |")
    print("|---|---|---|---|---|---|---|")
    for block, label, *_ in CELLS:
        rs = rows[block]
        gain = [r["final"] - r["gen0"] for r in rs]
        close = sum(1 for r in rs if r["gen0"] >= 0.95 * r["final"])
        print(f"| {label} | {len(rs)} | {statistics.median(r['evals'] for r in rs):,.0f} | "
              f"{statistics.fmean(r['gen0'] for r in rs):.1f} ({min(r['gen0'] for r in rs):.1f}-"
              f"{max(r['gen0'] for r in rs):.1f}) | {statistics.fmean(r['final'] for r in rs):.1f} "
              f"({min(r['final'] for r in rs):.1f}-{max(r['final'] for r in rs):.1f}) | "
              f"{statistics.fmean(gain):.1f} ({min(gain):.1f}-{max(gain):.1f}) | "
              f"{close}/{len(rs)} |")
    print()
    print("### Evaluations to a goal level (in-sample training fitness, levels from eq. 8.4)")
    print()
    print("| cell | " + " | ".join(
        f"best >= {level:.1f} (>= {k} of 6 scored): runs reaching it, Kaplan-Meier median "
        "evaluations" for k, level in LEVELS) + " |")
    print("|---|" + "---|" * len(LEVELS))
    for block, label, *_ in CELLS:
        rs = rows[block]
        cells = []
        for k, _ in LEVELS:
            times = [r[k] if r[k] is not None else r["evals"] for r in rs]
            events = [r[k] is not None for r in rs]
            cells.append(f"{sum(events)}/{len(rs)}, {fmt_evals(km_median(times, events))}")
        print(f"| {label} | " + " | ".join(cells) + " |")
    print()
    print("Per run: evaluations to each level (`-`: not within the run's budget, the last "
          "number):")
    print()
    print("| cell | " + " | ".join(f"s{r['seed']}" for r in rows[CELLS[0][0]]) + " |")
    print("|---|" + "---|" * len(rows[CELLS[0][0]]))
    for block, label, *_ in CELLS:
        parts = []
        for r in rows[block]:
            parts.append(" / ".join("-" if r[k] is None else f"{r[k]:,}" for k, _ in LEVELS) +
                         f" of {r['evals']:,}")
        print(f"| {label} | " + " | ".join(parts) + " |")

    held = held_out(studies)
    rng = random.Random(8120)
    print()
    print("### Held-out goals (the studies' trials: seeds no evolution or selection saw)")
    print()
    print("| block | controllers | condition | goals | goal rate [95%] | mean fitness [95%] | "
          "median steps to a goal (goals only) |")
    print("|---|---|---|---|---|---|---|")
    order = [b for b, *_ in CELLS] + [b + "-gen0" for b, *_ in CELLS]
    names = {"sim": "lut", "reality": "bullet"}
    for block in order:
        for cond in ("sim", "reality"):
            per = held[block][cond].values()
            g = sum(v[0] for v in per)
            t = sum(v[1] for v in per)
            fit = sum(v[2] for v in per) / t
            lo, hi = pooled_interval([(v[0], v[1]) for v in per], REPLICATES, rng)
            flo, fhi = pooled_interval([(v[2], v[1]) for v in per], REPLICATES, rng)
            steps = [x for v in per for x in v[3]]
            med = f"{statistics.median(steps):g}" if steps else "-"
            print(f"| `{block}` | {len(held[block][cond])} | {names[cond]} | {g}/{t} | "
                  f"{g / t:.3f} [{lo:.3f}, {hi:.3f}] | {fit:.1f} [{flo:.1f}, {fhi:.1f}] | {med} |")
    print()
    print("Differences (second minus first; 95% bootstrap over the controllers of each side):")
    print()
    print("| comparison | lut: goal rate | lut: fitness | bullet: goal rate | bullet: fitness |")
    print("|---|---|---|---|---|")
    pairs = [("mono-400x100", "hier-400x100"), ("mono-40x40", "hier-40x40"),
             ("hier-40x40", "hier-400x100"), ("mono-40x40", "mono-400x100"),
             ("hier-40x40-gen0", "hier-40x40"), ("hier-400x100-gen0", "hier-400x100"),
             ("mono-40x40-gen0", "mono-40x40"), ("mono-400x100-gen0", "mono-400x100")]
    for first, second in pairs:
        parts = []
        for cond in ("sim", "reality"):
            for value, digits in ((0, 3), (2, 1)):
                sides = [[(v[value], v[1]) for v in held[b][cond].values()]
                         for b in (first, second)]
                mean = [sum(x for x, _ in s) / sum(n for _, n in s) for s in sides]
                lo, hi = difference_interval(sides[0], sides[1], rng)
                parts.append(f"{mean[1] - mean[0]:+.{digits}f} [{lo:+.{digits}f}, {hi:+.{digits}f}]")
        print(f"| `{second}` - `{first}` | " + " | ".join(parts) + " |")
    print()
    print("Held-out goals per start (of 100: 10 controllers x 10 repeats; the angle is between the "
          "robot's heading and its direction to the goal centre):")
    print()
    st = starts(CONFIG)
    per_start = {}
    for study in studies:
        with open(os.path.join(study, "trials.csv"), newline="") as f:
            for r in csv.DictReader(f):
                key = (r["controller"].split("/")[1], r["condition"], int(r["start"]))
                per_start[key] = per_start.get(key, 0) + int(float(r["success"]))
    print("| block | condition | " + " | ".join(
        f"start {i} ({off:.0f} deg)" for i, (_, _, _, off) in enumerate(st)) + " |")
    print("|---|---|" + "---|" * len(st))
    for block in order:
        for cond in ("sim", "reality"):
            print(f"| `{block}` | {names[cond]} | " +
                  " | ".join(str(per_start.get((block, cond, i), 0)) for i in range(len(st))) +
                  " |")
    print()
    print("Per controller, held-out goals of 60 (lut / bullet):")
    print()
    seeds = rows[CELLS[0][0]]
    print("| block | " + " | ".join(f"s{r['seed']}" for r in seeds) + " |")
    print("|---|" + "---|" * len(seeds))
    for block in order:
        parts = []
        for s in [r["seed"] for r in seeds]:
            c = f"runs/{block}/s{s}/best.sexpr"
            parts.append(f"{held[block]['sim'][c][0]} / {held[block]['reality'][c][0]}")
        print(f"| `{block}` | " + " | ".join(parts) + " |")


if __name__ == "__main__":
    main()
