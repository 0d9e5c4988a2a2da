#!/usr/bin/python3
"""Ball position read from the index of the brightest pixel (thesis 7.1.2: "comparable
performance could probably be had from the index of the MAX pixel"), scored as the evolved
ball-position sensor is: |rank correlation| (Pearson r of tie-averaged ranks) with the ball's
position across the image, on the test split's images with a ball and no goal in view.

The reading is the pixel index of the maximum grey level (the first, leftmost, when several
pixels share it; and, as a variant, the mean index of the pixels that share it). Beside it, the
evolved sensors of the chapter 7 study (runs.csv, condition "shipped", 10 seeds, 32 pixels) and
a one-sample t-test of their test scores against the MAX-index score.

usage: max_pixel_position.py DATASET [--runs docs/results/chapter7-sensors/runs.csv]
  DATASET: the folder of `evoball dataset configs/datasets/default.yaml --set
  camera.renderer=osmesa` (the chapter 7 study's dataset)
"""
import argparse
import csv
import os
import statistics

import numpy as np
from scipy import stats


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dataset")
    ap.add_argument("--runs", default=os.path.join(os.path.dirname(__file__), "runs.csv"))
    a = ap.parse_args()
    with open(os.path.join(a.dataset, "labels.csv")) as f:
        labels = list(csv.DictReader(f))
    with open(os.path.join(a.dataset, "splits", "test.txt")) as f:
        test = [int(line) for line in f if line.strip()]
    chosen = [i for i in test
              if labels[i]["ball_present"] == "1" and labels[i]["goal_present"] == "0"]
    position = np.array([float(labels[i]["ball_position"]) for i in chosen])
    print(f"Test split: {len(chosen)} images with a ball and no goal in view.\n")
    print("| reading | pixels | rank correlation with ball position, abs |")
    print("|---|---|---|")
    scores = {}
    for pixels in (16, 32, 64):
        images = np.fromfile(os.path.join(a.dataset, f"images_{pixels}.u8"), dtype=np.uint8)
        images = images.reshape(-1, pixels)[chosen]
        first = images.argmax(axis=1)
        top = images == images.max(axis=1, keepdims=True)
        centre = (top * np.arange(pixels)).sum(axis=1) / top.sum(axis=1)
        for name, reading in (("index of the MAX pixel (leftmost of ties)", first),
                              ("index of the MAX pixel (mean of ties)", centre)):
            r = abs(stats.spearmanr(reading, position).statistic)
            scores[(name, pixels)] = r
            print(f"| {name} | {pixels} | {r:.4f} |")
    with open(a.runs) as f:
        gp = [float(r["test"]) for r in csv.DictReader(f)
              if r["sensor"] == "ball_position" and r["condition"] == "shipped"]
    m = statistics.fmean(gp)
    se = statistics.stdev(gp) / len(gp) ** 0.5
    print(f"| evolved ball-position sensor, chapter 7 study shipped config ({len(gp)} seeds, "
          f"validation-chosen) | 32 | {m:.4f} +- {se:.4f} (min {min(gp):.4f}, max {max(gp):.4f}) |")
    ref = scores[("index of the MAX pixel (leftmost of ties)", 32)]
    t = stats.ttest_1samp(gp, ref)
    print(f"\nEvolved sensors against the 32-pixel MAX index (leftmost): {m - ref:+.4f}, "
          f"one-sample t = {t.statistic:.2f}, two-sided p = {t.pvalue:.2g}.")


if __name__ == "__main__":
    main()
