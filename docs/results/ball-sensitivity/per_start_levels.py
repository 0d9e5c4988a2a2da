#!/usr/bin/python3
"""Success per start group and factor level of a one_at_a_time study (docs/studies.md).

Reads a study's trials.csv and groups its trials by condition and factor level (the factor set
at that level, or "default"), and the config's starts into two groups by the angle between the
robot's heading and its direction to the goal centre: `front` (below --behind-deg) and `behind`
(at or above it). Prints a Markdown table: per level, the mean of METRIC (default `scored`) from
each group with its 95% Wilson interval (a 0/1 metric; trials pooled over controllers), and
optionally writes it as CSV; with --plot, one PNG per factor (the behind group's rate against the
factor's value, the lut reference as a dashed line; for the levels of a crossed design, the
first factor on the x axis and one line per value of the others).

With --behind-deg none every start is in one group, `all`.

usage: per_start_levels.py STUDY_DIR CONFIG_YAML [--metric scored] [--behind-deg 105|none]
                           [--csv OUT] [--plot DIR]
"""
import csv
import math
import os
import re
import sys
from collections import defaultdict

GOAL = (0.8, 0.35)  # world::PitchParams defaults: goal centred on the wall x = 0.8 m


def start_angles(config):
    out = []
    for line in open(config):
        m = re.search(r"\{x_m: *([-\d.]+), *y_m: *([-\d.]+), *heading_deg: *([-\d.]+)", line)
        if m:
            x, y, h = map(float, m.groups())
            to_goal = math.degrees(math.atan2(GOAL[1] - y, GOAL[0] - x))
            out.append(abs((h - to_goal + 180.0) % 360.0 - 180.0))
    return out


def wilson(k, n, z=1.959964):
    if n == 0:
        return float("nan"), float("nan")
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return centre - half, centre + half


def main():
    args = sys.argv[1:]
    if len(args) < 2:
        sys.exit(__doc__)
    study, config = args[0], args[1]
    opts = dict(zip(args[2::2], args[3::2]))
    metric = opts.get("--metric", "scored")
    angles = start_angles(config)
    if opts.get("--behind-deg") == "none":
        groups = ("all",)
        group_of = ["all" for _ in angles]
        heading = f"{metric} over all starts; 95% Wilson intervals over the pooled trials\n"
    else:
        behind_deg = float(opts.get("--behind-deg", 105))
        groups = ("front", "behind")
        group_of = ["behind" if a >= behind_deg else "front" for a in angles]
        heading = (f"{metric} per start group (front: heading < {behind_deg:g} deg off the goal, "
                   f"starts {[i for i, g in enumerate(group_of) if g == 'front']}; behind: the "
                   "others); 95% Wilson intervals over the pooled trials\n")
    with open(os.path.join(study, "trials.csv")) as f:
        rows = list(csv.DictReader(f))
    fixed = {"cell", "controller", "condition", "backend", "trial", "start", "repeat", "seed"}
    metrics = {"fitness", "success", "steps", "steps_to_ball", "ball_revolutions", "spins",
               "spins_per_revolution", "steps_per_revolution", "ball_path_m", "straightness",
               "ball_speed_mps", "scored", "steps_to_score"}
    factors = [c for c in rows[0] if c not in fixed and c not in metrics]
    counts = defaultdict(lambda: [0, 0])
    order = []
    for r in rows:
        set_factors = [(k, r[k]) for k in factors if r[k] != ""]
        if set_factors:
            key = (r["condition"], ", ".join(k for k, _ in set_factors),
                   ", ".join(v for _, v in set_factors))
        else:
            key = (r["condition"], "default", "")
        if key not in order:
            order.append(key)
        g = group_of[int(r["start"])]
        value = float(r[metric])
        if math.isnan(value):
            continue
        counts[key + (g,)][0] += value
        counts[key + (g,)][1] += 1
    table = []
    for key in order:
        row = {"condition": key[0], "factor": key[1], "value": key[2]}
        for g in groups:
            k, n = counts[key + (g,)]
            lo, hi = wilson(k, n)
            row.update({f"{g}_k": int(round(k)), f"{g}_n": n, f"{g}_rate": k / n if n else float("nan"),
                        f"{g}_lo": lo, f"{g}_hi": hi})
        table.append(row)
    print(heading)
    print("| condition | factor | value | " + " | ".join(groups) + " |")
    print("|---|---|---|" + "---|" * len(groups))
    for r in table:
        cells = [f"{r[g + '_k']}/{r[g + '_n']} = {r[g + '_rate']:.2f} [{r[g + '_lo']:.2f}, "
                 f"{r[g + '_hi']:.2f}]" for g in groups]
        print(f"| {r['condition']} | {r['factor']} | {r['value']} | " + " | ".join(cells) + " |")
    if "--csv" in opts:
        with open(opts["--csv"], "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(table[0]))
            w.writeheader()
            w.writerows(table)
    if "--plot" in opts:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        os.makedirs(opts["--plot"], exist_ok=True)
        ref = [r for r in table if r["factor"] == "default"]
        crossed = sorted({r["factor"] for r in table if ", " in r["factor"]})
        for factor in factors + crossed:
            # one line per value of the other factors of a crossed level (first factor on x)
            lines = defaultdict(list)
            for r in table:
                if r["factor"] == factor:
                    values = r["value"].split(", ")
                    lines[", ".join(values[1:])].append((float(values[0]), r))
            if not lines:
                continue
            names = factor.split(", ")
            fig, ax = plt.subplots(figsize=(5, 3.4))
            for i, (rest, levels) in enumerate(sorted(lines.items())):
                levels.sort(key=lambda vr: vr[0])
                suffix = f", {', '.join(names[1:])} = {rest}" if rest else ""
                for g, colour in zip(groups[::-1], ("C3", "C0")):
                    xs = [v for v, _ in levels]
                    ys = [r[g + "_rate"] for _, r in levels]
                    lo = [r[g + "_lo"] for _, r in levels]
                    hi = [r[g + "_hi"] for _, r in levels]
                    style = ("o-", "s--", "^:")[i % 3]
                    ax.fill_between(xs, lo, hi, color=colour, alpha=0.15)
                    ax.plot(xs, ys, style, color=colour, label=f"bullet, {g}{suffix}")
            for g, colour in zip(groups[::-1], ("C3", "C0")):
                for r in ref:
                    ax.axhline(r[g + "_rate"], color=colour, ls="-.", lw=1,
                               label=f"{r['condition']}, {g}")
            if names[0] == "bullet.ball_rolling_resistance":
                ax.set_xscale("log")
            ax.set_xlabel(names[0])
            ax.set_ylabel(f"{metric} rate")
            ax.set_ylim(-0.02, 1.02)
            ax.legend(fontsize=7)
            fig.tight_layout()
            name = factor.replace(".", "_").replace(", ", "-x-")
            fig.savefig(os.path.join(opts["--plot"], f"starts-{name}-{metric}.png"), dpi=120)
            plt.close(fig)


if __name__ == "__main__":
    main()
