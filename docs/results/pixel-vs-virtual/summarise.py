#!/usr/bin/python3
"""Summarises the pixel-vs-virtual homing runs: per run, the evaluations (cumulative, from
stats.csv) until the evolution best first reached a fitness, the final evolution best, the
held-out line `evoball evolve` writes to the run's log.txt (24 fresh trials of the best of run)
and its size.

  summarise.py STUDY_DIR... [--reach F]
      (the studies' evolve runs: STUDY_DIR/runs/homing-{lee,pixel}/sN, configs/studies/
      virtual_homing.yaml and pixel_homing.yaml)
"""

import argparse
import csv
import os
import re
import statistics
import sys


def evolve_run(folder, reach, held_line, success_key, script):
    """One evolve run: cumulative evaluations (stats.csv) until the evolution best first reached
    `reach`, the final evolution best, and the held-out line of its log.txt (held_line: a regex
    whose groups are successes, trials, wall hits, mean fitness, nodes)."""
    with open(os.path.join(folder, "stats.csv")) as f:
        rows = list(csv.DictReader(f))
    evals, first = 0, None
    for r in rows:
        evals += int(r["evaluations"])
        if first is None and float(r["best"]) >= reach:
            first = evals
    log = open(os.path.join(folder, "log.txt")).read()
    held = re.search(held_line, log)
    if not held:
        sys.exit(f"{script}: no held-out line in {folder}/log.txt")
    return {"evals_total": evals, "evals_to_reach": first, "final_best": float(rows[-1]["best"]),
            success_key: int(held.group(1)), "trials": int(held.group(2)),
            "walls": int(held.group(3)), "held_mean": float(held.group(4)),
            "nodes": int(held.group(5))}


def run_row(folder, reach):
    return evolve_run(folder, reach,
                      r"held out: homing: (\d+)/(\d+) trials reached the ball, (\d+) hit a wall, "
                      r"mean fitness ([0-9.]+) of T = \d+, (\d+) nodes", "reached", "summarise.py")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("studies", nargs="+")
    p.add_argument("--reach", type=float, default=150.0)
    a = p.parse_args()
    print(f"| run | evaluations | evaluations to best >= {a.reach:g} | final evolution best | "
          "held out: reached / 24 | hit a wall | held-out mean fitness | nodes |")
    print("|---|---|---|---|---|---|---|---|")
    groups = {}
    for lang in ("lee", "pixel"):
        for s in range(1, 33):
            folders = [os.path.join(d, "runs", f"homing-{lang}", f"s{s}") for d in a.studies]
            folders = [f for f in folders if os.path.isdir(f)]
            if not folders:
                continue
            folder = folders[0]
            r = run_row(folder, a.reach)
            groups.setdefault(lang, []).append(r)
            reach = r["evals_to_reach"] if r["evals_to_reach"] is not None else "never"
            print(f"| {lang} s{s} | {r['evals_total']} | {reach} | {r['final_best']:g} | "
                  f"{r['reached']} | {r['walls']} | {r['held_mean']:.2f} | {r['nodes']} |")
    print()
    print("| controllers | runs | runs reaching the level | median evaluations to reach it | "
          "median final best | held-out success (all runs' trials) | median held-out mean | "
          "runs solving all 24 held-out trials | median nodes |")
    print("|---|---|---|---|---|---|---|---|---|")
    for lang, rs in groups.items():
        reached = [r["evals_to_reach"] for r in rs if r["evals_to_reach"] is not None]
        med_reach = statistics.median(reached) if reached else "-"
        succ = sum(r["reached"] for r in rs) / sum(r["trials"] for r in rs)
        solved = sum(1 for r in rs if r["reached"] == r["trials"])
        print(f"| {lang} | {len(rs)} | {len(reached)} | {med_reach} | "
              f"{statistics.median(r['final_best'] for r in rs):g} | {succ:.3f} | "
              f"{statistics.median(r['held_mean'] for r in rs):.2f} | {solved}/{len(rs)} | "
              f"{statistics.median(r['nodes'] for r in rs):g} |")


if __name__ == "__main__":
    main()
