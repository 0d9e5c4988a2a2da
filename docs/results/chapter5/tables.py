#!/usr/bin/env python3
"""Chapter 5's quantitative claims about the IR and odometry tables, measured on this project's
tables (data/ir_*.txt, data/odometry.txt: the reference model of docs/lut.md under the
thesis's protocols) and on the raw real Khepera samples (../shared/data/khepera-ir/, Nolfi and
Miglino's sampling; read here, nothing copied). Prints markdown tables:

1. range: the largest distance (body surface to object surface, mm) at which some sensor's mean
   reading is at least 0.01 (thesis 5.2: the ball becomes invisible at 28 mm, the wall at 48 mm);
2. positional sampling: over every pair of neighbouring poses (2 mm apart at one bearing, or 2
   degrees apart at one distance) where either reading is at least 0.01, the share whose
   readings differ by more than the noise sd of data/ir_noise.txt at their mean (thesis 5.2:
   "the variations due to changes in distance/angle being below the level of noise"), and the
   largest difference;
3. noise by sensor and object: per sensor, the noise sd estimated from each raw sample as
   docs/lut.md estimates the noise table (the second difference across neighbouring bearings,
   r[k-1] - 2 r[k] + r[k+1], has variance 6 sd^2 for independent noise; an upper estimate,
   curvature adds to it), over the poses reading 0.2 to 0.8 (thesis 5.2: noise "independent of
   the IR sensor and object being viewed");
4. odometry noise per 200 ms step over the 64 commands with a moving wheel: translation sd
   sqrt(sd_l^2 + sd_r^2) / 2 and heading sd sqrt(sd_l^2 + sd_r^2) / D, D = 53 mm (thesis 5.3:
   "translational noise is of order 10^-1 mm, heading noise is of order 10^0 degrees").

usage: docs/results/chapter5/tables.py [SAMPLES_DIR]   (default ../shared/data/khepera-ir)
run from the project root.
"""
import math
import os
import sys

WHEEL_BASE_MM = 53.0


def Noise():
    text = open("data/ir_noise.txt").read().split("\ndata\n")[1]
    return [tuple(map(float, line.split())) for line in text.split("\n") if line.strip()]


def NoiseSd(noise, m):
    for lo, hi, sd in noise:
        if lo <= m < hi:
            return sd
    return noise[-1][2]


def LutTable(path):
    """grid[d][a][s], first distance and step (mm)."""
    lines = open(path).read().split("\n")
    head = dict(line.split()[:2] for line in lines[: lines.index("data")] if " " in line)
    rows = [list(map(float, line.split())) for line in lines[lines.index("data") + 1:]
            if line.strip()]
    n_a = int(head["num_angles"])
    grid = [[rows[d * n_a + a][2:] for a in range(n_a)] for d in range(len(rows) // n_a)]
    return grid, float(head["first_distance_mm"]), float(head["distance_step_mm"])


def Sample(path):
    lines = open(path).read().split("\n")
    n_s, n_a, n_d, first, step = map(int, lines[0].split())
    grid, cur = [], None
    for line in lines[1:]:
        if line.startswith("TURN"):
            cur = []
            grid.append(cur)
        elif line.strip() and not line.startswith("END"):
            cur.append(list(map(float, line.split())))
    return grid, float(first), float(step)


def Range(grid, first, step):
    last = None
    for d, poses in enumerate(grid):
        if max(max(p) for p in poses) >= 0.01:
            last = first + d * step
    return last


def Sampling(grid, noise):
    n_d, n_a, n_s = len(grid), len(grid[0]), len(grid[0][0])
    out = []
    for pairs in ([(grid[d][a][s], grid[d + 1][a][s]) for d in range(n_d - 1)
                   for a in range(n_a) for s in range(n_s)],
                  [(grid[d][a][s], grid[d][(a + 1) % n_a][s]) for d in range(n_d)
                   for a in range(n_a) for s in range(n_s)]):
        live = [(x, y) for x, y in pairs if max(x, y) >= 0.01]
        above = sum(1 for x, y in live if abs(x - y) > NoiseSd(noise, (x + y) / 2))
        out.append((above / len(live), max(abs(x - y) for x, y in live)))
    return out


def SecondDifferenceSd(grid, sensor):
    n_a = len(grid[0])
    d2 = [grid[d][(a - 1) % n_a][sensor] - 2 * grid[d][a][sensor] + grid[d][(a + 1) % n_a][sensor]
          for d in range(len(grid)) for a in range(n_a) if 0.2 <= grid[d][a][sensor] <= 0.8]
    if len(d2) < 10:
        return None, len(d2)
    return math.sqrt(sum(x * x for x in d2) / len(d2) / 6), len(d2)


def main():
    samples = sys.argv[1] if len(sys.argv) > 1 else "../shared/data/khepera-ir"
    noise = Noise()
    tables = [("lut table `data/ir_wall.txt`", LutTable("data/ir_wall.txt")),
              ("lut table `data/ir_ball.txt`", LutTable("data/ir_ball.txt")),
              ("raw sample `khepera-wall.sample`", Sample(os.path.join(samples,
                                                                        "khepera-wall.sample"))),
              ("raw sample `khepera-cylinder.sample`",
               Sample(os.path.join(samples, "khepera-cylinder.sample")))]
    print("| table | distances sampled, mm | last distance with a reading >= 0.01, mm | "
          "2 mm neighbours differing by more than the noise sd | largest 2 mm difference | "
          "2 degree neighbours differing by more than the noise sd | largest 2 degree "
          "difference |")
    print("|---|---|---|---|---|---|---|")
    for name, (grid, first, step) in tables:
        (d_share, d_max), (a_share, a_max) = Sampling(grid, noise)
        print(f"| {name} | {first:.0f}-{first + (len(grid) - 1) * step:.0f} | "
              f"{Range(grid, first, step):.0f} | {d_share:.2f} | {d_max:.3f} | {a_share:.2f} | "
              f"{a_max:.3f} |")
    print()
    print("| raw sample | " + " | ".join(f"s{s}" for s in range(8)) + " |")
    print("|---" * 9 + "|")
    for name, (grid, _, _) in tables[2:]:
        cells = []
        for s in range(8):
            sd, n = SecondDifferenceSd(grid, s)
            cells.append("-" if sd is None else f"{sd:.3f} ({n})")
        print(f"| {name} | " + " | ".join(cells) + " |")
    print()
    rows = [list(map(float, line.split())) for line in
            open("data/odometry.txt").read().split("\ndata\n")[1].split("\n") if line.strip()]
    moving = [r for r in rows if r[3] > 0 or r[5] > 0]
    trans = sorted(math.hypot(r[3], r[5]) / 2 for r in moving)
    head = sorted(math.degrees(math.hypot(r[3], r[5]) / WHEEL_BASE_MM) for r in moving)
    print("| odometry `data/odometry.txt`, per step, over the commands with a moving wheel | "
          "min | median | max |")
    print("|---|---|---|---|")
    print(f"| translation sd, mm ({len(moving)} commands) | {trans[0]:.3f} | "
          f"{trans[len(trans) // 2]:.3f} | {trans[-1]:.3f} |")
    print(f"| heading sd, degrees | {head[0]:.3f} | {head[len(head) // 2]:.3f} | "
          f"{head[-1]:.3f} |")


if __name__ == "__main__":
    main()
