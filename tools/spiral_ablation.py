#!/usr/bin/env python3
"""Why spiralling needs so much search: runs the ablation studies and tabulates evaluations to
the first spiraller (docs/results/spiralling-search/README.md).

For every study file configs/studies/spiral_ablation/<arm>_<setting>.yaml (one suspect each,
one evolve block named after the GP setting, seeds 1-8), all `thesis` studies first, this runs
`evoball study FILE --out OUT/<arm>_<setting>` (kept when its summary.json exists; continued with
--resume when the folder holds an unfinished study), then reads every run's stats.csv and the
study's held-out trials.csv:

- first spiraller: the first generation after which the evolution's best so far (the `best`
  of log.txt's progress lines) has a training fitness of at least 100 (= 0.5 T with T = 200: a trial scores >= 100 exactly when it visits every sector
  within T, so a mean of 100 over the six training trials is all sectors on average; the
  thesis's "average best of run fitness corresponds to approximately visiting all the sectors");
  evaluations to it = the cumulative `evaluations` of stats.csv up to and including that
  generation; a run with none within the budget is censored at the budget;
- held out: how many of the best-of-run's 60 study trials visited all sectors (`success`), and
  whether that is most of them (>= 30 of 60: the shipped success criterion,
  docs/experiments.md).

The median over seeds is the Kaplan-Meier median (the smallest evaluation count at which the
estimated share of runs still without a spiraller is <= 0.5; "> budget" when it never is).
Writes OUT/summary.md, OUT/first_spiraller.csv and OUT/first_spiraller.png.

    tools/spiral_ablation.py --out runs/spiral-ablation --threads 2
"""

import argparse
import csv
import glob
import json
import os
import shutil
import re
import subprocess
import sys

THRESHOLD = 100.0
THESIS_EVALUATIONS = 2000  # the thesis's budget: 40 individuals x 50 generations
BUDGET_GENERATIONS = {"thesis": 100, "shipped": 5}  # the common censoring budget per setting
ARMS = ["baseline", "impossiball_mild", "start_80mm", "ir_ball_28mm", "no_proximity_rule",
        "sectors_4", "combined", "combined_minus_impossiball_mild", "combined_minus_start_80mm",
        "combined_minus_ir_ball_28mm", "combined_minus_no_proximity_rule",
        "combined_minus_sectors_4"]


def run_study(evoball, study, out, threads):
    if not os.path.exists(study) or os.path.exists(os.path.join(out, "summary.json")):
        return
    cmd = [evoball, "study", study, "--out", out, "--threads", str(threads), "--quiet"]
    if os.path.isdir(out) and os.listdir(out):
        cmd.append("--resume")
    print("+", " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True)


def first_spiraller(stats_path, budget_generations):
    """(evaluations to the first generation with best >= THRESHOLD, True) or (budget, False),
    the best training fitness within THESIS_EVALUATIONS and within the budget, and the
    evaluations the run made within the budget (its last generation if it stopped earlier)."""
    best_ever = {}  # generation -> the evolution's best so far (log.txt; stats.csv has the
    # population's best, which misses an individual replaced within its generation)
    with open(os.path.join(os.path.dirname(stats_path), "log.txt")) as f:
        for line in f:
            m = re.search(r" gen (\d+)/\d+  best (\S+) ", line)
            if m:
                best_ever[int(m.group(1))] = float(m.group(2))
    total, best, best_thesis, found = 0, 0.0, None, None
    with open(stats_path) as f:
        for row in csv.DictReader(f):
            g = int(row["generation"])
            if g > budget_generations:
                break
            total += int(row["evaluations"])
            if best_thesis is None and total > THESIS_EVALUATIONS:
                best_thesis = best if g > 0 else best_ever[g]
            best = max(best, best_ever[g])
            if found is None and best >= THRESHOLD:
                found = total
    if best_thesis is None:
        best_thesis = best
    return (found, True) if found is not None else (total, False), best_thesis, best, total


def km_median(times, events):
    """Kaplan-Meier median of right-censored times; None when the curve stays above 0.5."""
    at_risk = len(times)
    survival = 1.0
    for t in sorted(set(times)):
        d = sum(1 for x, e in zip(times, events) if x == t and e)
        c = sum(1 for x, e in zip(times, events) if x == t and not e)
        if d:
            survival *= 1.0 - d / at_risk
            if survival <= 0.5 + 1e-12:
                return t
        at_risk -= d + c
    return None


def median(xs):
    xs = sorted(xs)
    n = len(xs)
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


def km_curve(times, events):
    at_risk, survival, xs, ys = len(times), 1.0, [0], [1.0]
    for t in sorted(set(times)):
        d = sum(1 for x, e in zip(times, events) if x == t and e)
        c = sum(1 for x, e in zip(times, events) if x == t and not e)
        if d:
            xs.append(t)
            ys.append(survival)
            survival *= 1.0 - d / at_risk
            xs.append(t)
            ys.append(survival)
        at_risk -= d + c
    return xs, ys, survival


def held_out(study_dir):
    """controller -> (trials with all sectors, trials) from the study's trials.csv."""
    counts = {}
    with open(os.path.join(study_dir, "trials.csv")) as f:
        for row in csv.DictReader(f):
            ok, n = counts.get(row["controller"], (0, 0))
            counts[row["controller"]] = (ok + (float(row["success"]) == 1.0), n + 1)
    return counts


KEEP = ("summary.md", "summary.json", "cells.csv", "trials.csv")
KEEP_RUN = ("best.sexpr", "stats.csv")


def export_study(study_dir, dest):
    """Copies a study folder into dest without its bulky files: the summaries, trials.csv, the
    resolved configs and of every evolve run its best.sexpr and stats.csv."""
    for root, _, files in os.walk(study_dir):
        rel = os.path.relpath(root, study_dir)
        if rel.split(os.sep)[0] == "cells":
            continue
        for name in files:
            keep = (rel == "." and name in KEEP) or rel.split(os.sep)[0] == "configs" or (
                rel.split(os.sep)[0] == "runs" and name in KEEP_RUN)
            if keep:
                os.makedirs(os.path.join(dest, rel), exist_ok=True)
                shutil.copyfile(os.path.join(root, name), os.path.join(dest, rel, name))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="folder of the studies (one per arm)")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--evoball", default="evoball")
    ap.add_argument("--studies", default="configs/studies/spiral_ablation")
    ap.add_argument("--arms", default=",".join(ARMS), help="comma-separated subset, in order")
    ap.add_argument("--settings", default="thesis,shipped", help="GP settings, in run order")
    ap.add_argument("--no-run", action="store_true", help="only tabulate finished studies")
    ap.add_argument("--export", help="copy the tables, figure and light study files here")
    args = ap.parse_args()
    arms = args.arms.split(",")
    os.makedirs(args.out, exist_ok=True)
    rows = []
    settings = args.settings.split(",")
    if not args.no_run:
        for setting in settings:
            for arm in arms:
                run_study(args.evoball, os.path.join(args.studies, f"{arm}_{setting}.yaml"),
                          os.path.join(args.out, f"{arm}_{setting}"), args.threads)
    for arm in arms:
        for setting in settings:
            budget = BUDGET_GENERATIONS[setting]
            study_dir = os.path.join(args.out, f"{arm}_{setting}")
            if not os.path.exists(os.path.join(study_dir, "summary.json")):
                continue  # not run (the leave-one-out arms have thesis studies only)
            ho = held_out(study_dir)
            for stats in sorted(glob.glob(os.path.join(study_dir, "runs", setting, "s*",
                                                       "stats.csv")),
                                key=lambda p: int(p.split(os.sep)[-2][1:])):
                seed = int(stats.split(os.sep)[-2][1:])
                (evals, event), best_thesis, best, total = first_spiraller(stats, budget)
                ok, n = ho.get(f"runs/{setting}/s{seed}/best.sexpr", (0, 0))
                rows.append({"arm": arm, "setting": setting, "seed": seed, "evaluations": evals,
                             "budget_evaluations": total,
                             "spiraller": int(event), "best_at_2000": round(best_thesis, 2),
                             "best_in_budget": round(best, 2), "held_out_all_sectors": ok,
                             "held_out_trials": n, "passes": int(n > 0 and 2 * ok >= n)})
    with open(os.path.join(args.out, "first_spiraller.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()) if rows else ["arm"])
        w.writeheader()
        w.writerows(rows)

    lines = ["| arm | GP setting | evaluations of the longest run (budget: thesis 100, shipped 5 "
             "generations) | runs with a spiraller | "
             "censored | evaluations to the first spiraller, per seed | Kaplan-Meier median | "
             "best training fitness within 2,000 evaluations / within the budget, median | "
             "best-of-runs passing held out (>= 30/60) | held-out trials with all sectors, per "
             "seed (of 60) |", "|---|---|---|---|---|---|---|---|---|---|"]
    curves = {}
    for arm in arms:
        for setting in BUDGET_GENERATIONS:
            r = [x for x in rows if x["arm"] == arm and x["setting"] == setting]
            if not r:
                continue
            times = [x["evaluations"] for x in r]
            events = [bool(x["spiraller"]) for x in r]
            med = km_median(times, events)
            budget = max(x["budget_evaluations"] for x in r)
            per_seed = ", ".join(f"{x['evaluations']:,}" + ("" if x["spiraller"] else "+")
                                 for x in r)
            lines.append(
                f"| {arm} | {setting} | {budget:,} | {sum(events)}/{len(r)} | "
                f"{len(r) - sum(events)} | {per_seed} | "
                f"{'> budget' if med is None else f'{med:,}'} | "
                f"{median([x['best_at_2000'] for x in r]):.1f} / "
                f"{median([x['best_in_budget'] for x in r]):.1f} | "
                f"{sum(x['passes'] for x in r)}/{len(r)} | "
                f"{', '.join(str(x['held_out_all_sectors']) for x in r)} |")
            curves[(arm, setting)] = (times, events)
    text = "\n".join(lines) + "\n\n`+`: censored (no spiraller within the budget).\n"
    with open(os.path.join(args.out, "summary.md"), "w") as f:
        f.write(text)
    print(text)

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no figure", file=sys.stderr)
        return
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, setting in zip(axes, BUDGET_GENERATIONS):
        for arm in arms:
            if (arm, setting) not in curves:
                continue
            times, events = curves[(arm, setting)]
            xs, ys, last = km_curve(times, events)
            xs.append(max(times))
            ys.append(last)
            k = arms.index(arm)
            ax.step(xs, ys, where="post", label=arm, color=plt.cm.tab20(k % 20),
                    ls="--" if arm.startswith("combined_minus") else "-", lw=1.4)
        ax.set_title(f"{setting} GP setting")
        ax.set_xlabel("evaluations")
        ax.set_ylabel("share of runs without a spiraller")
        ax.set_ylim(-0.03, 1.03)
        ax.axhline(0.5, color="grey", lw=0.5, ls=":")
        ax.axvline(THESIS_EVALUATIONS, color="black", lw=0.6, ls=":")
        ax.text(THESIS_EVALUATIONS, 1.0, " the thesis's budget", fontsize=7, va="top")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "first_spiraller.png"), dpi=110)
    if args.export:
        os.makedirs(args.export, exist_ok=True)
        for name in ("summary.md", "first_spiraller.csv", "first_spiraller.png"):
            shutil.copyfile(os.path.join(args.out, name), os.path.join(args.export, name))
        for arm in arms:
            for setting in settings:
                study_dir = os.path.join(args.out, f"{arm}_{setting}")
                if os.path.exists(os.path.join(study_dir, "summary.json")):
                    export_study(study_dir, os.path.join(args.export, f"{arm}_{setting}"))


if __name__ == "__main__":
    main()
