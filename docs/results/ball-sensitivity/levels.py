#!/usr/bin/python3
"""Per condition level of a study (docs/studies.md): each metric's mean over the controllers of
their cell means, with the mean over controllers of the cells' 95% interval ends in brackets
(the band of tools/plot_study.py's dose-response plots). Reads cells.csv; prints Markdown.

usage: levels.py STUDY_DIR [--metric M ...]
"""
import csv
import os
import statistics
import sys
from collections import defaultdict


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    study = sys.argv[1]
    wanted = [sys.argv[i + 1] for i, a in enumerate(sys.argv) if a == "--metric"]
    with open(os.path.join(study, "cells.csv")) as f:
        cells = list(csv.DictReader(f))
    fixed = {"cell", "controller", "condition", "backend", "trials"}
    metrics = [c[:-5] for c in cells[0] if c.endswith("_mean")]
    if wanted:
        metrics = [m for m in metrics if m in wanted]
    factors = [c for c in cells[0] if c not in fixed and not any(
        c.startswith(m + "_") for m in [x[:-5] for x in cells[0] if x.endswith("_mean")])]
    groups = defaultdict(list)
    order = []
    for c in cells:
        set_factors = [(k, c[k]) for k in factors if c[k] != ""]
        key = (c["condition"],) + (set_factors[0] if set_factors else ("default", ""))
        if key not in order:
            order.append(key)
        groups[key].append(c)
    print("| condition | factor | value | " + " | ".join(metrics) + " |")
    print("|---|---|---|" + "---|" * len(metrics))
    for key in order:
        out = []
        for m in metrics:
            vals = [float(c[m + "_mean"]) for c in groups[key] if c[m + "_mean"] not in ("", "nan")]
            lo = [float(c[m + "_ci_lo"]) for c in groups[key] if c[m + "_ci_lo"] not in ("", "nan")]
            hi = [float(c[m + "_ci_hi"]) for c in groups[key] if c[m + "_ci_hi"] not in ("", "nan")]
            if not vals:
                out.append("n/a")
                continue
            digits = 3 if abs(statistics.mean(vals)) < 10 else 1
            out.append(f"{statistics.mean(vals):.{digits}f} [{statistics.mean(lo):.{digits}f}, "
                       f"{statistics.mean(hi):.{digits}f}]")
        print(f"| {key[0]} | {key[1]} | {key[2]} | " + " | ".join(out) + " |")


if __name__ == "__main__":
    main()
