#!/usr/bin/python3
"""Wall following of homing controllers (thesis section 8.3's over-fitting: "when the Khepera was
placed nearer to a wall it circled into the wall ... going off on a wall following tour").

Reads `evoball eval` output folders (trajectory.csv, trials.csv; format version 1) and prints, per group of controllers and
per start, over the trials from the chosen starts:
  reached  trials that reached the ball (within tau) / trials
  hit      trials in which the robot touched a wall (robot_wall event)
  d_mean   body-to-nearest-wall distance averaged over the trajectory, mm
  near     fraction of steps with the body within 10 mm of a wall
  along_mm robot path length while within 10 mm of a wall, mm (a wall-following tour is long)
  first    median and largest step of the first ball detection
  radius   median turning radius of the search (steps without the ball detected, moving more
           than 1 mm and turning), mm: path length / heading change of each such step
Body-to-wall distance = min(x, L - x, y, W - y) - robot radius, pitch 0.8 x 0.7 m, radius 28.5 mm.

usage: wall_following.py [--starts 6,7] [--csv OUT] GROUP=EVAL_DIR[,EVAL_DIR...] ...
"""
import csv
import math
import sys
from collections import defaultdict

LENGTH_M, WIDTH_M, ROBOT_RADIUS_M, NEAR_M = 0.8, 0.7, 0.0285, 0.010


def wall_distance(x, y):
    return min(x, LENGTH_M - x, y, WIDTH_M - y) - ROBOT_RADIUS_M


def median(values):
    values = sorted(values)
    if not values:
        return float("nan")
    n = len(values)
    return values[n // 2] if n % 2 else 0.5 * (values[n // 2 - 1] + values[n // 2])


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def trials_of(folder):
    verdict = {(int(r["start"]), int(r["repeat"])): r for r in read_csv(folder + "/trials.csv")}
    rows = defaultdict(list)
    with open(folder + "/trajectory.csv") as f:
        lines = [line for line in f if not line.startswith("#")]
    for r in csv.DictReader(lines):
        rows[(int(r["start"]), int(r["repeat"]))].append(r)
    out = []
    for (start, repeat), steps in sorted(rows.items()):
        steps.sort(key=lambda r: int(r["step"]))
        d = [wall_distance(float(r["robot_x_m"]), float(r["robot_y_m"])) for r in steps]
        along = 0.0
        for a, b, da in zip(steps, steps[1:], d):
            if da < NEAR_M:
                along += math.hypot(float(b["robot_x_m"]) - float(a["robot_x_m"]),
                                    float(b["robot_y_m"]) - float(a["robot_y_m"]))
        radii = []
        for a, b in zip(steps, steps[1:]):
            if a["ball_detector"] != "0":
                continue
            dist = math.hypot(float(b["robot_x_m"]) - float(a["robot_x_m"]),
                              float(b["robot_y_m"]) - float(a["robot_y_m"]))
            turn = abs((float(b["robot_theta_rad"]) - float(a["robot_theta_rad"]) + math.pi)
                       % (2 * math.pi) - math.pi)
            if dist > 0.001 and turn > 1e-6:
                radii.append(dist / turn)
        first = next((int(r["step"]) for r in steps if r["ball_detector"] != "0"), len(steps))
        v = verdict[(start, repeat)]
        out.append({"start": start, "repeat": repeat, "reached": v["reached_ball"] == "1",
                    "hit": v["robot_hit_wall"] == "1" or any(r["robot_wall"] == "1" for r in steps),
                    "d_mean": sum(d) / len(d), "near": sum(x < NEAR_M for x in d) / len(d),
                    "along": along, "radii": radii, "first": first})
    return out


def main():
    args = sys.argv[1:]
    starts, csv_out = None, None
    groups = []
    while args:
        a = args.pop(0)
        if a == "--starts":
            starts = {int(s) for s in args.pop(0).split(",")}
        elif a == "--csv":
            csv_out = args.pop(0)
        else:
            name, files = a.split("=", 1)
            groups.append((name, files.split(",")))
    if not groups:
        sys.exit(__doc__)
    table = []
    for name, files in groups:
        per_start = defaultdict(list)
        for f in files:
            for t in trials_of(f):
                if starts is None or t["start"] in starts:
                    per_start[t["start"]].append(t)
        for start in sorted(per_start):
            ts = per_start[start]
            n = len(ts)
            table.append({"group": name, "start": start, "trials": n,
                          "reached": sum(t["reached"] for t in ts),
                          "hit": sum(t["hit"] for t in ts),
                          "d_mean_mm": 1000 * sum(t["d_mean"] for t in ts) / n,
                          "near": sum(t["near"] for t in ts) / n,
                          "along_mm": 1000 * sum(t["along"] for t in ts) / n,
                          "along_max_mm": 1000 * max(t["along"] for t in ts),
                          "search_radius_mm": 1000 * median([x for t in ts for x in t["radii"]]),
                          "first_detection_median": median([t["first"] for t in ts]),
                          "first_detection_max": max(t["first"] for t in ts)})
    print("| controllers | start | reached the ball | touched a wall | mean body-wall distance, mm "
          "| steps within 10 mm of a wall | path within 10 mm of a wall, mean / max, mm "
          "| median search turning radius, mm | first ball detection, median / max step |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in table:
        print(f"| {r['group']} | {r['start']} | {r['reached']}/{r['trials']} | {r['hit']}/{r['trials']} "
              f"| {r['d_mean_mm']:.1f} | {100 * r['near']:.0f}% | {r['along_mm']:.0f} / "
              f"{r['along_max_mm']:.0f} | {r['search_radius_mm']:.0f} "
              f"| {r['first_detection_median']:g} / {r['first_detection_max']} |")
    if csv_out:
        with open(csv_out, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(table[0]))
            w.writeheader()
            w.writerows(table)


if __name__ == "__main__":
    main()
