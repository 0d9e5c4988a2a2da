#!/usr/bin/env python3
"""Goals per start of a push-to-goal transfer study (section 8.7: "the Khepera can start facing
up to 90 degrees from the goal and be able to score"). Reads a study's trials.csv and the
config's starts; prints a Markdown table: per start, the angle between the robot's heading and
its direction to the goal centre, and goals / trials per controller and condition (a study's
`condition` column; the `backend` column of a transfer's trials.csv). --pool sums over the
controllers.

usage: per_start_goals.py TRIALS_CSV CONFIG_YAML [--pool] [--csv OUT]
"""
import csv
import math
import re
import sys
from collections import defaultdict

GOAL = (0.8, 0.35)  # world::PitchParams defaults: goal centred on the wall x = 0.8 m


def starts(config):
    out = []
    for line in open(config):
        m = re.search(r"\{x_m: *([-\d.]+), *y_m: *([-\d.]+), *heading_deg: *([-\d.]+)", line)
        if m:
            x, y, h = map(float, m.groups())
            to_goal = math.degrees(math.atan2(GOAL[1] - y, GOAL[0] - x))
            off = (h - to_goal + 180.0) % 360.0 - 180.0
            out.append((x, y, h, abs(off)))
    return out


def main():
    trials, config = sys.argv[1], sys.argv[2]
    st = starts(config)
    goals = defaultdict(lambda: [0, 0])
    keys = []
    for r in csv.DictReader(open(trials)):
        name = r["controller"].split("/")[-1].replace(".sexpr", "")
        k = ("all" if "--pool" in sys.argv else name, r.get("condition") or r["backend"])
        if k not in keys:
            keys.append(k)
        g = goals[(k, int(r["start"]))]
        g[0] += int(float(r["scored"]))
        g[1] += 1
    print("| start (x, y, heading) | off the goal | " +
          " | ".join(f"{c} {b}" for c, b in keys) + " |")
    print("|---|---|" + "---|" * len(keys))
    rows = []
    for i, (x, y, h, off) in enumerate(st):
        cells = [f"{goals[(k, i)][0]}/{goals[(k, i)][1]}" for k in keys]
        rows.append([i, x, y, h, off] + [goals[(k, i)][0] for k in keys])
        print(f"| {i}: ({x:.3f}, {y:.3f}, {h:.0f}) | {off:.0f} deg | " + " | ".join(cells) + " |")
    if "--csv" in sys.argv:
        with open(sys.argv[sys.argv.index("--csv") + 1], "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["start", "x_m", "y_m", "heading_deg", "off_goal_deg"] +
                       [f"goals_{c}_{b}" for c, b in keys])
            w.writerows(rows)


if __name__ == "__main__":
    main()
