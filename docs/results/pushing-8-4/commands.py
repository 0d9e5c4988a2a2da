#!/usr/bin/python3
"""The pushers' motor commands per step (thesis 8.4: "the high-performance controllers push at
maximum forward speed for the most part, switching one motor to the next speed now and then to
keep the ball centred"), from `evoball eval --out` folders (trajectory.csv).

Per folder (one controller in one backend): over every applied command of every trial (each
row's left_level/right_level but the trial's last), the share of steps with both wheels at the
top level (7: 10 units forward), with one wheel at the top level and the other at the next (6:
8 units), with one at the top level and the other lower still, and anything else; the most
common command (left, right in units) and its share; and the changes of command per 100 steps. The shipped
speed levels are [-10, -6, -3, 0, 3, 6, 8, 10] units (world/params.h).

usage: commands.py EVAL_DIR ...
"""
import csv
import sys
from collections import Counter, defaultdict

LEVELS = [-10, -6, -3, 0, 3, 6, 8, 10]


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print("| eval folder | trials | steps | both wheels at 10 units | one at 10, the other at 8 "
          "| one at 10, the other below 8 | other commands | most common command (share) | "
          "command changes per 100 steps |")
    print("|---|---|---|---|---|---|---|---|---|")
    totals = defaultdict(int)
    for folder in sys.argv[1:]:
        with open(folder + "/trajectory.csv") as f:
            rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
        trials = defaultdict(list)
        for r in rows:
            trials[r["trial"]].append((int(r["left_level"]), int(r["right_level"])))
        count = defaultdict(int)
        common = Counter()
        for commands in trials.values():
            applied = commands[:-1]
            for c in applied:
                count["steps"] += 1
                common[(LEVELS[c[0]], LEVELS[c[1]])] += 1
                if c == (7, 7):
                    count["top"] += 1
                elif sorted(c) == [6, 7]:
                    count["next"] += 1
                elif max(c) == 7:
                    count["lower"] += 1
            count["changes"] += sum(a != b for a, b in zip(applied, applied[1:]))
        for k, v in count.items():
            totals[k] += v
        n = count["steps"]
        (left, right), k = common.most_common(1)[0]
        other = n - count["top"] - count["next"] - count["lower"]
        print(f"| `{folder}` | {len(trials)} | {n} | {count['top'] / n:.3f} | "
              f"{count['next'] / n:.3f} | {count['lower'] / n:.3f} | {other / n:.3f} | "
              f"{left}, {right} ({k / n:.3f}) | {100 * count['changes'] / n:.1f} |")
    n = totals["steps"]
    other = n - totals["top"] - totals["next"] - totals["lower"]
    print(f"| all | | {n} | {totals['top'] / n:.3f} | {totals['next'] / n:.3f} | "
          f"{totals['lower'] / n:.3f} | {other / n:.3f} | | {100 * totals['changes'] / n:.1f} |")


if __name__ == "__main__":
    main()
