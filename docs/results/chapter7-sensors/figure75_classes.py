#!/usr/bin/python3
"""Figure 7.5's claim on the shipped detectors: are the badly classified image classes small?

Thesis 7.2, figure 7.5: "The image classes consistently misclassified typically contain few
(< 10) images." Reads the characterisation of the shipped trained detectors on the default
dataset's test split (11,600 images; `evoball sensor characterise`, docs/vision.md): the class
rows of data/sensors/trained/<detector>_table.yaml.analysis.csv (proportion correct and image
count per image class; classes without test images are left out). A class counts as
consistently misclassified when at least half of its images are misclassified. Prints, per
detector, those classes and the five with the highest misclassification rate, with their image
counts. docs/results/thesis-claims.md, chapter 7, quotes it.

Usage: figure75_classes.py [ROOT]     # ROOT: the repository (default: three folders up)
"""

import csv
import pathlib
import sys

DETECTORS = ["ball_detector", "goal_detector"]


def Classes(path):
    """[(name, images, misclassified share)] of the classes with test images."""
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["factor"] == "" and int(r["images"]) > 0]
    return [(r["name"], int(r["images"]), 1.0 - float(r["mean"])) for r in rows]


def Main():
    root = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else pathlib.Path(__file__).parents[3]
    print("| detector | classes with test images | of them < 10 images | misclassified >= 0.5 "
          "(images) | the five worst classes: misclassified share (images) |")
    print("|---|---|---|---|---|")
    for detector in DETECTORS:
        path = root / "data/sensors/trained" / f"{detector}_table.yaml.analysis.csv"
        classes = Classes(path)
        if not classes:
            print(f"figure75_classes.py: {path}: no class rows", file=sys.stderr)
            return 1
        small = sum(1 for _, n, _ in classes if n < 10)
        bad = [(name, n, m) for name, n, m in classes if m >= 0.5]
        worst = sorted(classes, key=lambda c: -c[2])[:5]
        bad_text = "; ".join(f"`{name}` {m:.2f} ({n})" for name, n, m in bad) or "none"
        worst_text = "; ".join(f"`{name}` {m:.2f} ({n})" for name, n, m in worst)
        print(f"| {detector} | {len(classes)} | {small} | {len(bad)}: {bad_text} | {worst_text} |")
    return 0


if __name__ == "__main__":
    sys.exit(Main())
