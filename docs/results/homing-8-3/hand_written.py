#!/usr/bin/python3
"""Tables of docs/results/homing-8-3/hand-written (thesis 8.3: the homers beat "forward when the
ball is seen, turn otherwise"), from the study folder of configs/studies/homing_hand_written.yaml.

Per condition: each hand-written controller's held-out trials that reached the ball, mean
fitness with a 95% percentile bootstrap over its trials (10,000 replicates, seed 83), median
steps to the ball; then per block of evolved homers the mean of its 8 controllers' means
(min-max), the trials that reached the ball and the controllers whose mean is above the best and
above the worst hand-written controller.

usage: hand_written.py STUDY_DIR
"""
import csv
import random
import statistics
import sys
from collections import defaultdict

REPLICATES = 10000


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    cells = defaultdict(list)
    with open(sys.argv[1] + "/trials.csv") as f:
        for r in csv.DictReader(f):
            cells[(r["condition"], r["controller"])].append(r)
    rng = random.Random(83)
    for condition in sorted({c for c, _ in cells}, key=lambda c: (c != "lut", c)):
        print(f"\n### {condition}\n")
        print("| controller | reached the ball | fitness [95%] | steps to the ball, median |")
        print("|---|---|---|---|")
        hand = {}
        for (c, controller), rows in sorted(cells.items()):
            if c != condition or "/hand/" not in controller:
                continue
            fit = [float(r["fitness"]) for r in rows]
            boot = sorted(statistics.fmean(rng.choices(fit, k=len(fit))) for _ in range(REPLICATES))
            steps = [float(r["steps_to_ball"]) for r in rows if r["steps_to_ball"] not in ("", "nan")]
            hand[controller] = statistics.fmean(fit)
            print(f"| `{controller.split('/')[-1]}` | {sum(int(r['success']) for r in rows)}/"
                  f"{len(rows)} | {statistics.fmean(fit):.1f} [{boot[int(0.025 * REPLICATES)]:.1f}, "
                  f"{boot[int(0.975 * REPLICATES) - 1]:.1f}] | "
                  f"{statistics.median(steps) if steps else '-'} |")
        print("\n| evolved block | fitness, mean of the controllers' means (min-max) | reached the "
              "ball | controllers above the best / the worst hand-written |")
        print("|---|---|---|---|")
        for block in ("mean", "mean_of_min"):
            means, reached, total = [], 0, 0
            for (c, controller), rows in sorted(cells.items()):
                name = controller.split("/")[-1]
                if c == condition and "/hand/" not in controller and name.rsplit("-", 1)[0] == block:
                    means.append(statistics.fmean(float(r["fitness"]) for r in rows))
                    reached += sum(int(r["success"]) for r in rows)
                    total += len(rows)
            best, worst = max(hand.values()), min(hand.values())
            print(f"| {block} | {statistics.fmean(means):.1f} ({min(means):.1f}-{max(means):.1f}) | "
                  f"{reached}/{total} | {sum(m > best for m in means)} / "
                  f"{sum(m > worst for m in means)} of {len(means)} |")


if __name__ == "__main__":
    main()
