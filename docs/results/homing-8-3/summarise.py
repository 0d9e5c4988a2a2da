#!/usr/bin/python3
"""Tables of docs/results/homing-8-3 from the study folder of configs/studies/homing_8_3.yaml.

Per evolve block (runs/<block>/s<seed>) and condition: the mean over the block's controllers of
their mean held-out fitness (min-max over controllers), the thesis's "mean +- sd" (8.3.1: mean
and sd over one controller's 24 trials) for the median controller, trials that reached the ball
from the six corner/side starts (0-5) and from the two wall starts (6, 7), controllers clean in
all 24 trials; and from summary.json the bullet - lut comparison per block (controllers whose
Welch p < 0.05 after Holm's correction over all 32 controllers of the study).

usage: summarise.py STUDY_DIR
"""
import csv
import json
import os
import statistics
import sys
from collections import defaultdict


def main():
    study = sys.argv[1]
    with open(os.path.join(study, "trials.csv")) as f:
        rows = list(csv.DictReader(f))
    by = defaultdict(list)
    for r in rows:
        block = r["controller"].split("/")[1]
        by[(block, r["condition"], r["controller"])].append(r)
    blocks = []
    for (b, _, _) in by:
        if b not in blocks:
            blocks.append(b)
    conditions = []
    for (_, c, _) in by:
        if c not in conditions:
            conditions.append(c)
    print("| training | condition | fitness, mean of the 8 controllers' means (min-max) "
          "| median controller: mean +- sd over its 24 trials | reached the ball, starts 0-5 "
          "| reached the ball, wall starts 6-7 | controllers clean in 24/24 |")
    print("|---|---|---|---|---|---|---|")
    for b in blocks:
        for c in conditions:
            ctrls = sorted(k for k in by if k[0] == b and k[1] == c)
            means = [statistics.mean(float(r["fitness"]) for r in by[k]) for k in ctrls]
            order = sorted(range(len(ctrls)), key=lambda i: means[i])
            med = by[ctrls[order[len(order) // 2]]]
            med_f = [float(r["fitness"]) for r in med]
            corner = [int(float(r["success"])) for k in ctrls for r in by[k] if int(r["start"]) < 6]
            wall = [int(float(r["success"])) for k in ctrls for r in by[k] if int(r["start"]) >= 6]
            clean = sum(all(float(r["success"]) == 1 for r in by[k]) for k in ctrls)
            print(f"| {b} | {c} | {statistics.mean(means):.1f} ({min(means):.1f}-{max(means):.1f}) "
                  f"| {statistics.mean(med_f):.0f} +- {statistics.stdev(med_f):.0f} "
                  f"({ctrls[order[len(order) // 2]][2].split('/')[2]}) "
                  f"| {sum(corner)}/{len(corner)} | {sum(wall)}/{len(wall)} | {clean} of {len(ctrls)} |")
    summary = json.load(open(os.path.join(study, "summary.json")))
    print()
    print("| training | bullet - lut fitness, per controller (Welch p after Holm < 0.05 marked *) |")
    print("|---|---|")
    for comp in summary["comparisons"]:
        fit = comp["metrics"]["fitness"] if "metrics" in comp else comp["fitness"]
        per = fit["controllers"]
        rho = fit["transferability_rank_correlation"]
        for b in blocks:
            cells = []
            for p in per:
                if p["controller"].split("/")[1] != b:
                    continue
                star = "*" if p["welch_p_holm"] is not None and p["welch_p_holm"] < 0.05 else ""
                cells.append(f"{p['controller'].split('/')[2]} {p['difference']:+.1f}{star}")
            print(f"| {b} | {', '.join(cells)} |")
        print(f"\ntransferability rank correlation over all {rho['n']} controllers: rho = "
              f"{rho['rho']:.2f} [{rho['ci_lo']:.2f}, {rho['ci_hi']:.2f}], p = {rho['p']:.3f}")


if __name__ == "__main__":
    main()
