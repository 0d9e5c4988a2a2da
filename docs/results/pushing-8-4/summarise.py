#!/usr/bin/python3
"""Tables of docs/results/pushing-8-4 from the study folder of configs/studies/pushing_8_4.yaml.

Per evolve block (runs/<block>/s<seed>) and condition: the mean over the block's controllers of
their mean held-out fitness (min-max), trials that pushed the ball into a wall, the mean ball
path straightness and speed; then per block and non-reference condition the controllers whose
fitness differs from lut's (Welch p < 0.05 after Holm's correction over the study's 21
controllers), with the mean difference.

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
    with open(os.path.join(study, "cells.csv")) as f:
        cells = list(csv.DictReader(f))
    by = defaultdict(list)
    order = []
    for c in cells:
        key = (c["controller"].split("/")[1], c["condition"])
        if key not in order:
            order.append(key)
        by[key].append(c)
    print("| training | condition | fitness, mean of the 7 controllers' means (min-max) "
          "| ball pushed into a wall | ball path straightness | ball speed, mm/s |")
    print("|---|---|---|---|---|---|")
    for key in order:
        cs = by[key]
        fit = [float(c["fitness_mean"]) for c in cs]
        wall = sum(round(float(c["success_mean"]) * int(c["trials"])) for c in cs)
        n = sum(int(c["trials"]) for c in cs)
        straight = statistics.mean(float(c["straightness_mean"]) for c in cs)
        speed = statistics.mean(float(c["ball_speed_mps_mean"]) for c in cs)
        print(f"| {key[0]} | {key[1]} | {statistics.mean(fit):.1f} ({min(fit):.1f}-{max(fit):.1f}) "
              f"| {wall}/{n} | {straight:.2f} | {1000 * speed:.0f} |")
    summary = json.load(open(os.path.join(study, "summary.json")))
    print()
    print("| training | condition - lut | mean difference in fitness | controllers different "
          "after Holm (Welch, 5%) |")
    print("|---|---|---|---|")
    for comp in summary["comparisons"]:
        per = comp["metrics"]["fitness"]["controllers"]
        blocks = []
        for p in per:
            b = p["controller"].split("/")[1]
            if b not in blocks:
                blocks.append(b)
        for b in blocks:
            ps = [p for p in per if p["controller"].split("/")[1] == b]
            sig = [f"{p['controller'].split('/')[2]} {p['difference']:+.1f}" for p in ps
                   if p["welch_p_holm"] is not None and p["welch_p_holm"] < 0.05]
            diff = statistics.mean(p["difference"] for p in ps)
            print(f"| {b} | {comp['other']['condition']} | {diff:+.1f} | {len(sig)} of {len(ps)}"
                  f"{': ' + ', '.join(sig) if sig else ''} |")


if __name__ == "__main__":
    main()
