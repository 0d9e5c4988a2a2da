#!/usr/bin/env python3
"""Rescale the distance axis of an evoball IR table (docs/formats.md, "IR and odometry tables").

The reading at distance d of the output equals the input's reading at d * (old range / new
range), linearly interpolated between the input's distance rows, so the whole response curve
(saturation, fall-off and the last non-zero row) contracts onto the new range; bearings, sensors
and the noise are untouched. The output keeps the input's first distance and step and has as many
rows as fit in the new range.

    tools/scale_ir_table.py data/ir_ball.txt --range-mm 28 -o data/ir_ball_28mm.txt
"""

import argparse
import sys


def read_table(path):
    header, rows, in_data = [], [], False
    with open(path) as f:
        for line in f:
            if not in_data:
                header.append(line.rstrip("\n"))
                if line.strip() == "data":
                    in_data = True
                continue
            if line.strip():
                rows.append([float(x) for x in line.split()])
    meta = {}
    for line in header:
        parts = line.split(None, 1)
        if len(parts) == 2 and not line.startswith("#"):
            meta[parts[0]] = parts[1]
    return header, meta, rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("table", help="input IR table (e.g. data/ir_ball.txt)")
    ap.add_argument("--range-mm", type=float, required=True, help="new last distance, mm")
    ap.add_argument("-o", "--out", required=True, help="output table")
    args = ap.parse_args()
    header, meta, rows = read_table(args.table)
    first = float(meta["first_distance_mm"])
    step = float(meta["distance_step_mm"])
    n_old = int(meta["num_distances"])
    n_angles = int(meta["num_angles"])
    old_range = first + step * (n_old - 1)
    scale = old_range / args.range_mm
    n_new = int(round((args.range_mm - first) / step)) + 1
    if n_new < 2 or args.range_mm > old_range:
        sys.exit(f"{args.table}: --range-mm must be in ({first + step}, {old_range}]")
    # rows are distance-major: row (i, a) at index i * n_angles + a.
    if len(rows) != n_old * n_angles:
        sys.exit(f"{args.table}: {len(rows)} data rows, expected {n_old * n_angles}")

    def reading(i, a):
        return rows[i * n_angles + a][2:]

    out = []
    for line in header:
        key = line.split(None, 1)[0] if line.strip() else ""
        if key == "num_distances":
            line = f"num_distances {n_new}"
        elif key == "source":
            line = (f"{line} | distances scaled by {args.range_mm:g}/{old_range:g} "
                    f"(tools/scale_ir_table.py --range-mm {args.range_mm:g})")
        out.append(line)
    for j in range(n_new):
        d_new = first + step * j
        x = (d_new * scale - first) / step  # fractional row of the input
        i0 = min(int(x), n_old - 2)
        w = x - i0
        for a in range(n_angles):
            lo, hi = reading(i0, a), reading(i0 + 1, a)
            values = [(1 - w) * p + w * q for p, q in zip(lo, hi)]
            angle = rows[i0 * n_angles + a][1]
            out.append(f"{d_new:g} {angle:g} " + " ".join(f"{v:.6f}" for v in values))
    with open(args.out, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
