#!/usr/bin/python3
"""How a spiraller turns relative to the ball, from `evoball eval` trajectories.

For each trajectory.csv (docs/formats.md) prints the ball revolutions (the robot's unwrapped
bearing around the ball / 2 pi, summed over the trials), the net spins per revolution (the
unwrapped turn of the heading relative to that bearing / 2 pi, as the study metric
`spins_per_revolution`), the gross turn per revolution (the same with every step's turn counted
positive: a robot that turns back and forth scores here but not in the net figure), and the share
of steps whose two wheel speeds have opposite signs (turning on the spot). README.md, section 2,
quotes it.

Usage: turning.py TRAJECTORY.csv...
"""

import csv
import math
import sys

SPEED_LEVELS = (-10, -6, -3, 0, 3, 6, 8, 10)  # world::RobotParams::speed_levels


def Wrap(a):
    """a in [-pi, pi)."""
    return (a + math.pi) % (2 * math.pi) - math.pi


def Main():
    print("| trajectory | trials | steps | ball revolutions | net spins per revolution | "
          "gross turns per revolution | steps with opposite wheel speeds |")
    print("|---|---|---|---|---|---|---|")
    for path in sys.argv[1:]:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
        revolutions = net = gross = 0.0
        opposite = 0
        previous = {}
        for r in rows:
            x, y = float(r["robot_x_m"]), float(r["robot_y_m"])
            bearing = math.atan2(y - float(r["ball_y_m"]), x - float(r["ball_x_m"]))
            relative = float(r["robot_theta_rad"]) - bearing
            if r["trial"] in previous:
                b0, r0 = previous[r["trial"]]
                revolutions += Wrap(bearing - b0)
                net += Wrap(relative - r0)
                gross += abs(Wrap(relative - r0))
            previous[r["trial"]] = (bearing, relative)
            left = SPEED_LEVELS[int(r["left_level"])]
            right = SPEED_LEVELS[int(r["right_level"])]
            opposite += left * right < 0
        turns = abs(revolutions) / (2 * math.pi)
        print(f"| {path} | {len(previous)} | {len(rows)} | {turns:.1f} | "
              f"{abs(net) / (2 * math.pi) / turns:.2f} | {gross / (2 * math.pi) / turns:.2f} | "
              f"{opposite / len(rows):.3f} |")
    return 0


if __name__ == "__main__":
    sys.exit(Main())
