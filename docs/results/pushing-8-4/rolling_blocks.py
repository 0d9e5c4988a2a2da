#!/usr/bin/python3
"""Tables of configs/studies/pushing_8_4_rolling.yaml: per training block (the controller file
name's stem before -s<seed>) and condition level, the mean over the block's 7 controllers of their
held-out cell means (fitness, pushed into a wall, straightness), and at each level Welch's test of
noisy_ball against wall_bonus over the controllers' mean fitness (the controller is the unit: 7
against 7).

usage: rolling_blocks.py STUDY_DIR
"""
import csv
import math
import os
import statistics
import sys
from collections import defaultdict


def welch(a, b):
    ma, mb = statistics.mean(a), statistics.mean(b)
    va, vb = statistics.variance(a) / len(a), statistics.variance(b) / len(b)
    t = (mb - ma) / math.sqrt(va + vb)
    df = (va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1))
    # two-sided p from Student's t by the regularised incomplete beta (continued fraction)
    x = df / (df + t * t)
    return mb - ma, t, df, betainc(df / 2, 0.5, x)


def betainc(a, b, x):
    if x <= 0 or x >= 1:
        return 0.0 if x <= 0 else 1.0
    lbeta = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b)
    front = math.exp(math.log(x) * a + math.log(1 - x) * b + lbeta) / a
    f, c, d = 1.0, 1.0, 0.0
    for i in range(200):
        m = i // 2
        if i == 0:
            num = 1.0
        elif i % 2 == 0:
            num = m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m))
        else:
            num = -((a + m) * (a + b + m) * x) / ((a + 2 * m) * (a + 2 * m + 1))
        d = 1 + num * d
        d = 1 / (d if abs(d) > 1e-30 else 1e-30)
        c = 1 + num / c if abs(c) > 1e-30 else 1e-30
        f *= c * d
        if abs(1 - c * d) < 1e-12:
            break
    return front * (f - 1)


def main():
    study = sys.argv[1]
    with open(os.path.join(study, "cells.csv")) as f:
        cells = list(csv.DictReader(f))
    by = defaultdict(list)
    levels = []
    for c in cells:
        block = os.path.basename(c["controller"]).rsplit("-s", 1)[0]
        level = (c["condition"], c["bullet.ball_rolling_resistance"])
        if level not in levels:
            levels.append(level)
        by[(block, level)].append(c)
    blocks = ["wall_bonus", "noisy_ball", "no_wall_bonus"]
    print("| condition | rolling resistance | " + " | ".join(
        f"{b}: fitness / into a wall / straightness" for b in blocks) +
        " | noisy_ball - wall_bonus fitness (Welch over controllers) |")
    print("|---|---|" + "---|" * (len(blocks) + 1))
    for level in levels:
        out = []
        for b in blocks:
            cs = by[(b, level)]
            out.append(f"{statistics.mean(float(c['fitness_mean']) for c in cs):.1f} / "
                       f"{statistics.mean(float(c['success_mean']) for c in cs):.2f} / "
                       f"{statistics.mean(float(c['straightness_mean']) for c in cs):.2f}")
        a = [float(c["fitness_mean"]) for c in by[("wall_bonus", level)]]
        b = [float(c["fitness_mean"]) for c in by[("noisy_ball", level)]]
        diff, t, df, p = welch(a, b)
        out.append(f"{diff:+.1f} (t = {t:.2f}, df = {df:.1f}, p = {p:.3f})")
        print(f"| {level[0]} | {level[1] or 'n/a'} | " + " | ".join(out) + " |")


if __name__ == "__main__":
    main()
