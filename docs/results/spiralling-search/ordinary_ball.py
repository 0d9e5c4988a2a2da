#!/usr/bin/python3
"""Tables of docs/results/spiralling-search/ordinary-ball (thesis 8.5: before the impossiball,
pushing the ball off-centre round a circle satisfied equation 8.3).

From the study folder of configs/studies/spiralling_ordinary_ball.yaml: per group of
controllers (evolved with the box ball; the shipped impossiball config's spirallers) and
condition, the held-out trials that visited every sector and the ball's path length (median).
From `evoball eval --out` folders of the box-ball controllers (trajectory.csv): per controller,
the median over its trials of the ball path's straightness (displacement / path length), of the
total turn of the ball's direction of travel (degrees) and of the share of steps with the robot
touching the ball.

usage: ordinary_ball.py STUDY_DIR [EVAL_DIR ...]
"""
import csv
import math
import statistics
import sys
from collections import defaultdict


def Group(controller):
    return "evolved with the box ball" if "box_ball" in controller else \
        "shipped config (impossiball) spirallers"


def Shape(folder):
    with open(folder + "/trajectory.csv") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    trials = defaultdict(list)
    for r in rows:
        trials[r["trial"]].append(r)
    straight, turn, contact = [], [], []
    for steps in trials.values():
        ball = [(float(r["ball_x_m"]), float(r["ball_y_m"])) for r in steps]
        path = sum(math.dist(a, b) for a, b in zip(ball, ball[1:]))
        straight.append(math.dist(ball[0], ball[-1]) / path if path > 0 else float("nan"))
        total, previous = 0.0, None
        for a, b in zip(ball, ball[1:]):
            if math.dist(a, b) > 1e-4:  # the ball moved this step
                heading = math.atan2(b[1] - a[1], b[0] - a[0])
                if previous is not None:
                    total += math.remainder(heading - previous, 2 * math.pi)
                previous = heading
        turn.append(abs(math.degrees(total)))
        contact.append(sum(r["robot_ball"] == "1" for r in steps) / len(steps))
    return len(trials), statistics.median(straight), statistics.median(turn), \
        statistics.median(contact)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    groups = defaultdict(list)
    with open(sys.argv[1] + "/trials.csv") as f:
        for r in csv.DictReader(f):
            groups[(Group(r["controller"]), r["condition"])].append(r)
    print("| controllers | condition | trials with every sector visited | ball path, m, median "
          "(min-max) |")
    print("|---|---|---|---|")
    for (group, condition), rows in sorted(groups.items()):
        path = [float(r["ball_path_m"]) for r in rows]
        print(f"| {group} | {condition} | {sum(int(r['success']) for r in rows)}/{len(rows)} | "
              f"{statistics.median(path):.3f} ({min(path):.3f}-{max(path):.3f}) |")
    if len(sys.argv) > 2:
        print("\n| eval folder | trials | ball path straightness, median | turn of the ball's "
              "direction, degrees, median | steps touching the ball, median share |")
        print("|---|---|---|---|---|")
        for folder in sys.argv[2:]:
            n, s, t, c = Shape(folder)
            print(f"| `{folder}` | {n} | {s:.2f} | {t:.0f} | {c:.2f} |")


if __name__ == "__main__":
    main()
