#!/usr/bin/python3
"""Does pushing the ball alter the robot's movement? (thesis 5.3: "the robot's movement is not
altered when it pushes the ball", a provisional assumption of the look-up-table simulator.)

From `evoball eval --out` folders (trajectory.csv): every step driven with both wheels at the
same forward command, split by whether the robot touched the ball in that step. The command of
row k drives step k + 1 (pose k to pose k + 1), whose contacts are row k + 1's. Per backend and
command: steps, the mean forward speed along the heading (mm/s) and the mean absolute turn rate
(degrees/s), with and without contact.

usage: contact_motion.py BACKEND=EVAL_DIR[,EVAL_DIR...] ...
"""
import csv
import math
import statistics
import sys
from collections import defaultdict

STEP_S = 0.2
LEVELS = [-10, -6, -3, 0, 3, 6, 8, 10]


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print("| backend | command (units) | steps without / with ball contact | forward speed, mm/s: "
          "without / with | turn rate, deg/s: without / with |")
    print("|---|---|---|---|---|")
    for arg in sys.argv[1:]:
        backend, folders = arg.split("=", 1)
        speed = defaultdict(list)
        turn = defaultdict(list)
        for folder in folders.split(","):
            with open(folder + "/trajectory.csv") as f:
                rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
            for a, b in zip(rows, rows[1:]):
                if a["trial"] != b["trial"] or a["left_level"] != a["right_level"]:
                    continue
                level = LEVELS[int(a["left_level"])]
                if level <= 0:
                    continue
                th = float(a["robot_theta_rad"])
                dx = float(b["robot_x_m"]) - float(a["robot_x_m"])
                dy = float(b["robot_y_m"]) - float(a["robot_y_m"])
                key = (level, b["robot_ball"] == "1")
                speed[key].append(1000 * (dx * math.cos(th) + dy * math.sin(th)) / STEP_S)
                turn[key].append(abs(math.degrees(math.remainder(
                    float(b["robot_theta_rad"]) - th, 2 * math.pi))) / STEP_S)
        for level in sorted({k[0] for k in speed}):
            free, contact = (level, False), (level, True)
            if not speed[free] or not speed[contact]:
                continue
            print(f"| {backend} | {level}, {level} | {len(speed[free])} / {len(speed[contact])} | "
                  f"{statistics.fmean(speed[free]):.1f} / {statistics.fmean(speed[contact]):.1f} | "
                  f"{statistics.fmean(turn[free]):.1f} / {statistics.fmean(turn[contact]):.1f} |")


if __name__ == "__main__":
    main()
