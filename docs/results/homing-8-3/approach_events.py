#!/usr/bin/python3
"""Two events of the homers' approach (thesis 8.3: "Occasionally the Khepera is deceived by the
goal, moving a substantial distance towards it, or loses the ball whilst heading towards it - in
which case it circles until it picks it up again ... Both of these are a result of the
unreliability of the ball detector"), from `evoball eval --out` folders (trajectory.csv).

From the poses, by geometry (the camera's 36-degree field of view on the robot's heading,
occlusion ignored): the ball is **in view** when its centre's bearing is within 18 degrees plus
its angular radius (ball radius 32.5 mm); the goal is **in view** when any of 7 points spread
along its mouth (x = 0.8 m, y 0.2-0.5 m) is within 18 degrees.
- **deceived by the goal**: a run of consecutive steps in which the ball detector fires with the
  ball out of view and the goal in view (a false detection on the goal), over which the robot
  gets at least 5 cm closer to the goal's centre (also given: 10 cm; and, looser, the same over
  a run of steps with the ball out of view and the goal in view that holds at least one false
  detection);
- **loses the ball and circles**: the ball in view and detected for 2 or more consecutive steps,
  then out of view for 5 or more steps, during which the robot turns by 180 degrees or more,
  and afterwards back in view and detected before the trial ends (also given: the same with any
  turn).
Per backend over all folders given: trials, trials with each event, and in how many of the
trials with an event the robot still reached the ball.

usage: approach_events.py BACKEND=EVAL_DIR[,EVAL_DIR...] ...
"""
import csv
import math
import sys
from collections import defaultdict

HALF_FOV = math.radians(18.0)
BALL_RADIUS_M = 0.0325
GOAL = [(0.8, 0.2 + 0.05 * i) for i in range(7)]
GOAL_CENTRE = (0.8, 0.35)
SUBSTANTIAL_M = (0.05, 0.10)


def Bearing(row, point):
    x, y, th = float(row["robot_x_m"]), float(row["robot_y_m"]), float(row["robot_theta_rad"])
    return abs(math.remainder(math.atan2(point[1] - y, point[0] - x) - th, 2 * math.pi))


def BallInView(row):
    ball = (float(row["ball_x_m"]), float(row["ball_y_m"]))
    d = math.dist((float(row["robot_x_m"]), float(row["robot_y_m"])), ball)
    return Bearing(row, ball) <= HALF_FOV + math.asin(min(1.0, BALL_RADIUS_M / max(d, 1e-9)))


def GoalInView(row):
    return any(Bearing(row, p) <= HALF_FOV for p in GOAL)


def GoalDistance(row):
    return math.dist((float(row["robot_x_m"]), float(row["robot_y_m"])), GOAL_CENTRE)


def Deceived(steps, strict=True):
    """The largest approach to the goal, m, over a run of consecutive steps of false detections
    on the goal (strict), or of steps with the ball out of view and the goal in view that holds
    at least one false detection (not strict)."""
    best, start, fired = 0.0, None, False
    for i, r in enumerate(steps + [None]):
        false = r is not None and r["ball_detector"] == "1" and not BallInView(r) and GoalInView(r)
        inside = false if strict else (r is not None and not BallInView(r) and GoalInView(r))
        if inside and start is None:
            start, fired = i, False
        if inside:
            fired = fired or false
        elif start is not None:
            if fired:
                best = max(best, GoalDistance(steps[start]) - GoalDistance(steps[i - 1]))
            start = None
    return best


def LostAndCircled(steps, min_turn=math.pi):
    seen, i, n = 0, 0, len(steps)
    while i < n:
        r = steps[i]
        if BallInView(r) and r["ball_detector"] == "1":
            seen += 1
            i += 1
            continue
        if seen >= 2 and not BallInView(r):
            j, turn = i, 0.0
            while j < n and not BallInView(steps[j]):
                if j > i:
                    turn += math.remainder(float(steps[j]["robot_theta_rad"])
                                           - float(steps[j - 1]["robot_theta_rad"]), 2 * math.pi)
                j += 1
            if j - i >= 5 and abs(turn) >= min_turn and any(
                    BallInView(s) and s["ball_detector"] == "1" for s in steps[j:]):
                return True
            i = j
        else:
            i += 1
        seen = 0
    return False


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print("| backend | trials | deceived by the goal, >= 5 cm (of them reached the ball) | "
          ">= 10 cm | the same over runs with the ball out of view and the goal in view that "
          "hold a false detection, >= 5 cm | lost the ball and circled (of them reached the ball) "
          "| lost the ball for 5 or more steps and found it again, any turn |")
    print("|---|---|---|---|---|---|---|")
    for arg in sys.argv[1:]:
        backend, folders = arg.split("=", 1)
        n, deceived, far, loose, lost, lost_any = 0, [], 0, 0, [], 0
        for folder in folders.split(","):
            with open(folder + "/trajectory.csv") as f:
                rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
            with open(folder + "/trials.csv") as f:
                reached = {r["trial"]: r["reached_ball"] == "1"
                           for r in csv.DictReader(line for line in f if not line.startswith("#"))}
            trials = defaultdict(list)
            for r in rows:
                trials[r["trial"]].append(r)
            for t, steps in trials.items():
                n += 1
                d = Deceived(steps)
                if d >= SUBSTANTIAL_M[0]:
                    deceived.append(reached[t])
                far += d >= SUBSTANTIAL_M[1]
                loose += Deceived(steps, strict=False) >= SUBSTANTIAL_M[0]
                if LostAndCircled(steps):
                    lost.append(reached[t])
                lost_any += LostAndCircled(steps, min_turn=0.0)
        print(f"| {backend} | {n} | {len(deceived)} ({sum(deceived)}) | {far} | {loose} | "
              f"{len(lost)} ({sum(lost)}) | {lost_any} |")


if __name__ == "__main__":
    main()
