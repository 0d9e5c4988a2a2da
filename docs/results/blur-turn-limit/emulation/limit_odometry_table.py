#!/usr/bin/python3
"""Writes an odometry table (docs/formats.md) in which the row of every command whose nominal turn
rate exceeds LIMIT degrees/s holds the row of world::LimitTurnRate's replacement command: the
turn-rate limit emulated by a table, for a build without world.robot.max_turn_dps.

  limit_odometry_table.py data/odometry.txt OUT.txt 45    # prints each replaced command on stderr
"""
import math, sys
src, dst, limit = sys.argv[1], sys.argv[2], float(sys.argv[3])
units = [-10, -6, -3, 0, 3, 6, 8, 10]
unit, base = 0.008, 0.053
speed = lambda i: units[i] * unit
turn = lambda l, r: math.degrees((speed(r) - speed(l)) / base)
def limited(l, r):
    if abs(turn(l, r)) <= limit + 1e-9: return (l, r)
    best, bd, bm = (l, r), math.inf, math.inf
    for a in range(8):
        for b in range(8):
            if abs(turn(a, b)) > limit + 1e-9: continue
            dl, dr = speed(a) - speed(l), speed(b) - speed(r)
            d, m = dl * dl + dr * dr, abs(dl + dr)
            if d < bd - 1e-15 or (abs(d - bd) <= 1e-15 and m < bm - 1e-15):
                best, bd, bm = (a, b), d, m
    return best
lines = open(src).read().split("\n")
head, rows = [], {}
i = lines.index("data")
head = lines[:i + 1]
for ln in lines[i + 1:]:
    if not ln.strip() or ln.startswith("#"): continue
    f = ln.split()
    rows[(int(f[0]), int(f[1]))] = f[2:]
out = [h if not h.startswith("source") else h + f"; rows of commands turning faster than {limit:g} deg/s replaced by world::LimitTurnRate's command" for h in head]
for l in range(8):
    for r in range(8):
        a, b = limited(l, r)
        out.append(f"{l} {r} " + " ".join(rows[(a, b)]))
        if (a, b) != (l, r): print(f"({l},{r}) -> ({a},{b})", file=sys.stderr)
open(dst, "w").write("\n".join(out) + "\n")
