#!/usr/bin/python3
"""Summarises the pixel-vs-virtual push-to-goal studies: per evolve run of each study folder,
the evaluations (cumulative, from stats.csv) until the evolution best first reached a fitness,
the final evolution best, the held-out line `evoball evolve` logged (6 fresh trials of the best
of run) and its size; then per side the study's fresh trials (cells.csv: mean fitness and
success per condition over the eight controllers).

  summarise_push.py STUDY_DIR [STUDY_DIR ...] [--reach F]   (run folders STUDY_DIR/runs/NAME/sS)
"""

import argparse
import csv
import glob
import os
import statistics

from summarise import evolve_run  # the same folder: the homing runs' summary


def run_row(folder, reach):
    return evolve_run(folder, reach,
                      r"held out: push_to_goal: (\d+)/(\d+) trials scored, (\d+) hit a wall, "
                      r"mean fitness ([0-9.]+) of T = \d+, (\d+) nodes", "scored",
                      "summarise_push.py")


def seed_of(folder):
    return int(os.path.basename(folder)[1:])


def main():
    p = argparse.ArgumentParser()
    p.add_argument("studies", nargs="+")
    p.add_argument("--reach", type=float, default=400.0)
    a = p.parse_args()
    print(f"| run | evaluations | evaluations to best >= {a.reach:g} | final evolution best | "
          "held out: scored / 6 | hit a wall | held-out mean fitness | nodes |")
    print("|---|---|---|---|---|---|---|---|")
    groups = {}
    for study in a.studies:
        folders = [f for f in glob.glob(os.path.join(study, "runs", "*", "s*")) if os.path.isdir(f)]
        for folder in sorted(folders, key=seed_of):
            name = os.path.basename(os.path.dirname(folder))
            r = run_row(folder, a.reach)
            groups.setdefault(name, []).append(r)
            reach = r["evals_to_reach"] if r["evals_to_reach"] is not None else "never"
            print(f"| {name} s{seed_of(folder)} | {r['evals_total']} | {reach} | "
                  f"{r['final_best']:.1f} | {r['scored']} | {r['walls']} | {r['held_mean']:.2f} | "
                  f"{r['nodes']} |")
    print()
    print("| controllers | runs | runs reaching the level | median evaluations to reach it | "
          "median final best | held-out: trials scored (all runs) | median held-out mean | "
          "median nodes |")
    print("|---|---|---|---|---|---|---|---|")
    for name, rs in groups.items():
        reached = [r["evals_to_reach"] for r in rs if r["evals_to_reach"] is not None]
        med_reach = f"{statistics.median(reached):g}" if reached else "-"
        scored = sum(r["scored"] for r in rs)
        trials = sum(r["trials"] for r in rs)
        print(f"| {name} | {len(rs)} | {len(reached)} | {med_reach} | "
              f"{statistics.median(r['final_best'] for r in rs):.1f} | {scored}/{trials} | "
              f"{statistics.median(r['held_mean'] for r in rs):.2f} | "
              f"{statistics.median(r['nodes'] for r in rs):g} |")
    print()
    print("| study | condition | backend | controllers | trials | mean fitness | success "
          "(scored) |")
    print("|---|---|---|---|---|---|---|")
    for study in a.studies:
        with open(os.path.join(study, "cells.csv")) as f:
            cells = list(csv.DictReader(f))
        by = {}
        for c in cells:
            by.setdefault((c["condition"], c["backend"]), []).append(c)
        for (cond, backend), cs in by.items():
            n = sum(int(c["trials"]) for c in cs)
            fit = sum(float(c["fitness_mean"]) * int(c["trials"]) for c in cs) / n
            succ = sum(float(c["success_mean"]) * int(c["trials"]) for c in cs) / n
            print(f"| {os.path.basename(study.rstrip('/'))} | {cond} | {backend} | {len(cs)} | {n} | "
                  f"{fit:.2f} | {succ:.3f} |")


if __name__ == "__main__":
    main()
