#!/usr/bin/python3
"""Full circles of the monolithic push-to-goal controllers and their orbit's size (thesis 8.7:
"in reality ... full circling happens occasionally but the diameter of orbit is usually larger
than the size of the stadium"), from `evoball eval --out` folders (trajectory.csv).

Per trial: the robot's heading, unwrapped, from the start; the trial circles fully when it has
turned by 360 degrees (net, either way) before it ends; the orbit's diameter is that of the
first full circle, 2 L / (2 pi) with L the robot's path length from the start to the step where
the turn reaches 360 degrees (the mean curvature over that turn; L includes the first contact
with the ball, a few cm). Per backend over all folders given: trials, trials with a full circle,
the diameter's median and quartiles, the share of those orbits wider than the pitch's 0.7 m
width, the share whose robot touched a wall during the circle, the share of the circle's steps in
which the robot touches the ball (median), and the goals of the trials with
and without a full circle; then, over the steps in which the robot touches the ball, the
diameter 2 L / |turn| of its path while it pushes (trials turning by 10 degrees or more in
contact), whether or not the circle closes.

usage: orbits.py BACKEND=EVAL_DIR[,EVAL_DIR...] ...   e.g. lut=runs/orbit/lut/a,runs/orbit/lut/b
"""
import csv
import math
import statistics
import sys
from collections import defaultdict

PITCH_WIDTH_M = 0.7


def Trials(folder):
    with open(folder + "/trajectory.csv") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    trials = defaultdict(list)
    for r in rows:
        trials[r["trial"]].append(r)
    return trials.values()


def FirstCircle(steps):
    """(diameter m, touched a wall, share of its steps touching the ball) of the first full
    circle, or None."""
    turn, length, wall, contact = 0.0, 0.0, False, 0
    for k, (a, b) in enumerate(zip(steps, steps[1:]), 1):
        contact += b["robot_ball"] == "1"
        turn += math.remainder(float(b["robot_theta_rad"]) - float(a["robot_theta_rad"]),
                               2 * math.pi)
        length += math.dist((float(a["robot_x_m"]), float(a["robot_y_m"])),
                            (float(b["robot_x_m"]), float(b["robot_y_m"])))
        wall = wall or b["robot_wall"] == "1"
        if abs(turn) >= 2 * math.pi:
            return length / math.pi, wall, contact / k
    return None


def PushingDiameter(steps):
    """2 L / |turn| over the steps the robot touches the ball (the curvature of its path while it
    pushes), m; None when it turns less than 10 degrees in contact (a straight push)."""
    turn, length = 0.0, 0.0
    for a, b in zip(steps, steps[1:]):
        if b["robot_ball"] != "1":
            continue
        turn += math.remainder(float(b["robot_theta_rad"]) - float(a["robot_theta_rad"]),
                               2 * math.pi)
        length += math.dist((float(a["robot_x_m"]), float(a["robot_y_m"])),
                            (float(b["robot_x_m"]), float(b["robot_y_m"])))
    return 2 * length / abs(turn) if abs(turn) >= math.radians(10) else None


def Quartiles(xs):
    q = statistics.quantiles(xs, n=4) if len(xs) > 1 else [xs[0]] * 3
    return f"{q[1]:.2f} ({q[0]:.2f}-{q[2]:.2f})"


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print("| backend | trials | with a full circle | orbit diameter, m, median (quartiles) | "
          "orbits wider than 0.7 m | orbits touching a wall | goals: trials with a full circle "
          "/ without | steps touching the ball during the circle, median share | trials turning while pushing | diameter of the path while pushing, m, "
          "median (quartiles) | wider than 0.7 m |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for arg in sys.argv[1:]:
        backend, folders = arg.split("=", 1)
        n, circles, goals_c, goals_n, pushing = 0, [], 0, 0, []
        for folder in folders.split(","):
            for steps in Trials(folder):
                n += 1
                scored = steps[-1]["ball_in_goal"] == "1"
                c = FirstCircle(steps)
                p = PushingDiameter(steps)
                if p is not None:
                    pushing.append(p)
                if c is None:
                    goals_n += scored
                else:
                    circles.append(c)
                    goals_c += scored
        d = [c[0] for c in circles]
        k = len(circles)
        print(f"| {backend} | {n} | {k} | {Quartiles(d) if d else '-'} | "
              f"{sum(x > PITCH_WIDTH_M for x in d)}/{k} | {sum(c[1] for c in circles)}/{k} | "
              f"{goals_c}/{k} / {goals_n}/{n - k} | "
              f"{statistics.median(c[2] for c in circles) if circles else float('nan'):.2f} | "
              f"{len(pushing)} | "
              f"{Quartiles(pushing) if pushing else '-'} | "
              f"{sum(x > PITCH_WIDTH_M for x in pushing)}/{len(pushing)} |")


if __name__ == "__main__":
    main()
