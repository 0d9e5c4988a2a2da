#!/usr/bin/python3
"""Bonus alone against the full pushing fitness, from the study folder of
configs/studies/pushing_bonus_only.yaml (thesis 8.4, note 4).

Per condition, the difference bonus_only - wall_bonus of the mean over each block's 7
controllers of their held-out means (fitness under the shipped equation 8.2 with the wall bonus,
trials that pushed the ball into a wall, steps to the end of the trial, ball path straightness),
with a 95% percentile bootstrap over the controllers (each replicate draws 7 controllers of each
block with replacement; 10,000 replicates, seed 84).

usage: bonus_only.py STUDY_DIR
"""
import csv
import random
import statistics
import sys
from collections import defaultdict

BLOCKS = ("wall_bonus", "bonus_only")
METRICS = (("fitness", "fitness", 1), ("success", "pushed into a wall (share of trials)", 3),
           ("steps", "steps to the wall (trial length)", 1), ("straightness", "straightness", 3))
REPLICATES = 10000


def main():
    trials = defaultdict(list)
    with open(sys.argv[1] + "/trials.csv") as f:
        for row in csv.DictReader(f):
            trials[(row["condition"], row["controller"].split("/")[1], row["controller"])].append(row)
    conditions = sorted({k[0] for k in trials}, key=lambda c: (c != "lut", c))
    print("| condition | measure | wall_bonus (full fitness) | bonus_only | bonus_only - wall_bonus "
          "[95%] |")
    print("|---|---|---|---|---|")
    rng = random.Random(84)
    for condition in conditions:
        for metric, label, digits in METRICS:
            means = {b: [statistics.fmean(float(r[metric]) for r in rows)
                         for (c, block, _), rows in sorted(trials.items())
                         if c == condition and block == b] for b in BLOCKS}
            diff = statistics.fmean(means["bonus_only"]) - statistics.fmean(means["wall_bonus"])
            boot = sorted(statistics.fmean(rng.choices(means["bonus_only"], k=len(means["bonus_only"])))
                          - statistics.fmean(rng.choices(means["wall_bonus"], k=len(means["wall_bonus"])))
                          for _ in range(REPLICATES))
            lo, hi = boot[int(0.025 * REPLICATES)], boot[int(0.975 * REPLICATES) - 1]
            f = f"{{:.{digits}f}}"
            print(f"| {condition} | {label} | {f.format(statistics.fmean(means['wall_bonus']))} | "
                  f"{f.format(statistics.fmean(means['bonus_only']))} | {diff:+.{digits}f} "
                  f"[{lo:+.{digits}f}, {hi:+.{digits}f}] |")


if __name__ == "__main__":
    main()
