#!/usr/bin/python3
"""Path measures of ball-pushing controllers (thesis 8.4: without the wall bonus "controllers would
push the ball in a circle of diameter approximately equal to arena size"; 8.4.1: with the noisy
ball model they "moved more slowly and exhibited spinning behaviour").

Reads `evoball eval` output folders (trajectory.csv, trials.csv; format version 1) and prints per
group of controllers, over all their trials:
  wall      trials that pushed the ball into a wall / trials
  diameter  the ball path's extent (largest distance between two of its positions), mm: mean
  robot     robot speed, path length / trial time, mm/s: mean
  turn      robot's total absolute heading change per trial, revolutions: mean
  spin      steps turning on the spot (heading change above 10 deg with under 2 mm of travel)
            as a share of all steps
Control step 0.2 s (world::RobotParams::control_step_s).

usage: pushing_paths.py [--csv OUT] GROUP=EVAL_DIR[,EVAL_DIR...] ...
"""
import csv
import math
import sys
from collections import defaultdict

STEP_S = 0.2


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def trials_of(folder):
    verdict = {(int(r["start"]), int(r["repeat"])): r for r in read_csv(folder + "/trials.csv")}
    rows = defaultdict(list)
    for r in read_csv(folder + "/trajectory.csv"):
        rows[(int(r["start"]), int(r["repeat"]))].append(r)
    out = []
    for key, steps in sorted(rows.items()):
        steps.sort(key=lambda r: int(r["step"]))
        ball = [(float(r["ball_x_m"]), float(r["ball_y_m"])) for r in steps]
        robot = [(float(r["robot_x_m"]), float(r["robot_y_m"])) for r in steps]
        theta = [float(r["robot_theta_rad"]) for r in steps]
        diameter = max(math.dist(a, b) for a in ball for b in ball)
        path = sum(math.dist(a, b) for a, b in zip(robot, robot[1:]))
        turns = [abs((b - a + math.pi) % (2 * math.pi) - math.pi) for a, b in zip(theta, theta[1:])]
        spins = sum(1 for t, a, b in zip(turns, robot, robot[1:])
                    if t > math.radians(10) and math.dist(a, b) < 0.002)
        n = max(1, len(steps) - 1)
        out.append({"wall": verdict[key]["pushed_into_wall"] == "1", "diameter": diameter,
                    "speed": path / (n * STEP_S), "turn": sum(turns) / (2 * math.pi),
                    "spin": spins / n})
    return out


def main():
    args = sys.argv[1:]
    csv_out = None
    groups = []
    while args:
        a = args.pop(0)
        if a == "--csv":
            csv_out = args.pop(0)
        else:
            name, folders = a.split("=", 1)
            groups.append((name, folders.split(",")))
    if not groups:
        sys.exit(__doc__)
    table = []
    for name, folders in groups:
        ts = [t for f in folders for t in trials_of(f)]
        n = len(ts)
        table.append({"group": name, "trials": n, "wall": sum(t["wall"] for t in ts),
                      "diameter_mm": 1000 * sum(t["diameter"] for t in ts) / n,
                      "robot_speed_mm_s": 1000 * sum(t["speed"] for t in ts) / n,
                      "turn_rev": sum(t["turn"] for t in ts) / n,
                      "spin_share": sum(t["spin"] for t in ts) / n})
    print("| controllers, backend | ball pushed into a wall | ball path extent, mm | robot speed, mm/s "
          "| robot's total turn per trial, revolutions | steps spinning on the spot |")
    print("|---|---|---|---|---|---|")
    for r in table:
        print(f"| {r['group']} | {r['wall']}/{r['trials']} | {r['diameter_mm']:.0f} "
              f"| {r['robot_speed_mm_s']:.1f} | {r['turn_rev']:.2f} | {100 * r['spin_share']:.1f}% |")
    if csv_out:
        with open(csv_out, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(table[0]))
            w.writeheader()
            w.writerows(table)


if __name__ == "__main__":
    main()
