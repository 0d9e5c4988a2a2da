#!/usr/bin/python3
"""Thesis 7.2: "image class was shown to have the largest effect on performance" (one-way
analyses of variance of the detectors' per-image correctness on the test set, at p = 0.01).

For each detector given: its per-image correctness on the dataset's test split (sensor_eval.py,
which reproduces evoball's test score exactly), then one one-way ANOVA per factor over the whole
test split: the image class (world::ImageClassName, labels.csv `image_class`), each of the
characterisation's factors (ball and goal width, distance and angle, ball position, ball visible
fraction; 5 equal-count buckets among the images that have the object, plus one bucket for the
images without it) and the light level (5 equal-count buckets). The effect size is eta^2 =
between-bucket / total sum of squares. Prints, per factor, the median over the detectors of
eta^2, F and p, and for how many detectors the factor's eta^2 is the largest.

usage: class_anova.py DATASET SENSOR.yaml ...
"""
import math
import os
import statistics
import sys

import numpy as np
from scipy import stats

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sensor_eval  # noqa: E402

FACTORS = ["ball_width_deg", "ball_distance_m", "ball_angle_deg", "ball_position",
           "ball_visible_fraction", "goal_width_deg", "goal_distance_m", "goal_angle_deg",
           "light_level"]
BINS = 5


def Buckets(labels, factor):
    """A bucket label per image for one factor."""
    present_key = ("ball_present" if factor.startswith("ball_") else
                   "goal_present" if factor.startswith("goal_") else None)
    values = []
    for r in labels:
        v = float(r[factor])
        absent = (present_key is not None and r[present_key] != "1") or math.isnan(v)
        values.append(None if absent else v)
    present = sorted(v for v in values if v is not None)
    edges = [present[int(len(present) * k / BINS)] for k in range(1, BINS)]
    return ["absent" if v is None else str(int(np.searchsorted(edges, v, side="right")))
            for v in values]


def Anova(correct, groups):
    by = {}
    for c, g in zip(correct, groups):
        by.setdefault(g, []).append(c)
    samples = [np.array(v, dtype=float) for v in by.values() if len(v) > 1]
    f, p = stats.f_oneway(*samples)
    allv = np.concatenate(samples)
    total = ((allv - allv.mean()) ** 2).sum()
    between = sum(len(s) * (s.mean() - allv.mean()) ** 2 for s in samples)
    return between / total, float(f), float(p), len(samples)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    dataset, sensors = sys.argv[1], sys.argv[2:]
    results = {}
    for path in sensors:
        sensor = sensor_eval.Load(path)
        labels, grey = sensor_eval.Split(dataset, "test", sensor["language"]["pixels"])
        kind = "ball_present" if sensor["sensor"] == "ball_detector" else "goal_present"
        raw = sensor_eval.Raw(sensor, grey)
        correct = ((raw > 0) == np.array([r[kind] == "1" for r in labels])).astype(float)
        results[path] = {"image class": Anova(correct, [r["image_class"] for r in labels])}
        for factor in FACTORS:
            results[path][factor] = Anova(correct, Buckets(labels, factor))
    names = ["image class"] + FACTORS
    largest = {n: 0 for n in names}
    for r in results.values():
        largest[max(names, key=lambda n: r[n][0])] += 1
    print(f"{len(sensors)} detectors, test split ({len(labels)} images)\n")
    print("| factor | buckets | eta^2, median (min-max) | F, median | p, median (max) | largest "
          "eta^2 for |")
    print("|---|---|---|---|---|---|")
    for n in names:
        eta = [r[n][0] for r in results.values()]
        f = [r[n][1] for r in results.values()]
        p = [r[n][2] for r in results.values()]
        k = statistics.median(r[n][3] for r in results.values())
        print(f"| {n} | {k:g} | {statistics.median(eta):.4f} ({min(eta):.4f}-{max(eta):.4f}) | "
              f"{statistics.median(f):.1f} | {statistics.median(p):.2g} ({max(p):.2g}) | "
              f"{largest[n]} of {len(sensors)} |")


if __name__ == "__main__":
    main()
