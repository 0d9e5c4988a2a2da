#!/usr/bin/python3
"""Mean held-out fitness of the spiralling best-of-runs, per study of this folder.

Reads the `cells.csv` of every study under ablation/ (condition `held_out`: 60 held-out trials
per best-of-run) and of table-8-2/study/ (condition `check`: the same 6 starts x 10 repeats on
that study's held-out seeds) and prints, per study, the number of best-of-runs, the mean of
their mean fitness (equation 8.3, T = 200) and its range. docs/results/thesis-claims.md, 8.5,
quotes it.

Usage: held_out_fitness.py [FOLDER]     # FOLDER: docs/results/spiralling-search
"""

import csv
import pathlib
import sys


def Rows(cells, condition):
    """The mean fitness of each controller's cell of one condition."""
    with open(cells, newline="") as f:
        return [float(r["fitness_mean"]) for r in csv.DictReader(f) if r["condition"] == condition]


def Main():
    folder = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent)
    studies = [(p.parent.relative_to(folder), "held_out", p)
               for p in sorted(folder.glob("ablation/*/cells.csv"))]
    studies.append((pathlib.Path("table-8-2/study"), "check", folder / "table-8-2/study/cells.csv"))
    print("| study | condition | best-of-runs | mean held-out fitness | min-max |")
    print("|---|---|---|---|---|")
    for name, condition, cells in studies:
        values = Rows(cells, condition)
        if not values:
            print(f"held_out_fitness.py: {cells}: no '{condition}' cells", file=sys.stderr)
            return 1
        print(f"| {name} | {condition} | {len(values)} | {sum(values) / len(values):.1f} | "
              f"{min(values):.1f}-{max(values):.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(Main())
