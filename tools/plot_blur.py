#!/usr/bin/python3
"""Figures of the motion-blur studies (Debian's python3-matplotlib; no PyPI packages).

  tools/plot_blur.py response CSV [CSV ...] -o OUT.png [--label NAME ...]
      Miss rate of a detector against turn rate, one line per light level, from the CSVs that
      `evoball sensor blur-response` writes (docs/vision.md), with the cluster-bootstrap 95%
      interval as a band; one panel per CSV (--label names the panels, default the file names).

  tools/plot_blur.py goals STUDY_DIR [STUDY_DIR ...] -o OUT.png [--factor sensors.light_level]
      [--metric scored] [--label NAME ...]
      The share of trials scoring (or another 0/1 metric) against the light level, one line per
      condition, pooled over the controllers, with a 95% interval from a bootstrap over the
      controllers (each resample draws controllers with replacement and pools their trials);
      conditions the factor does not apply to are dashed horizontal lines. One panel per study
      folder (its trials.csv, docs/studies.md). The pooled numbers are printed.
"""

import argparse
import csv
import math
import os
import random
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def fail(message):
    print(f"plot_blur.py: error: {message}", file=sys.stderr)
    sys.exit(2)


def read_csv(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        fail(f"{path}: {e.strerror}")


def response(args):
    panels = len(args.csv)
    fig, axes = plt.subplots(1, panels, figsize=(5.2 * panels, 4.2), squeeze=False, sharey=True)
    for k, path in enumerate(args.csv):
        rows = read_csv(path)
        ax = axes[0][k]
        lights = sorted({float(r["light_level"]) for r in rows}, reverse=True)
        for light in lights:
            sel = sorted((r for r in rows if float(r["light_level"]) == light),
                         key=lambda r: float(r["spin_dps"]))
            x = [float(r["spin_dps"]) for r in sel]
            y = [float(r["miss_rate"]) for r in sel]
            lo = [float(r["miss_cluster_lo"]) for r in sel]
            hi = [float(r["miss_cluster_hi"]) for r in sel]
            t = sum(float(r["mean_integration_s"]) for r in sel) / len(sel)
            line, = ax.plot(x, y, marker="o", label=f"light {light:g} (t = {1000 * t:.0f} ms)")
            ax.fill_between(x, lo, hi, color=line.get_color(), alpha=0.18, linewidth=0)
        label = args.label[k] if args.label and k < len(args.label) else os.path.basename(path)
        ax.set_title(label, fontsize=10)
        ax.set_xlabel("turn rate on the spot, degrees/s")
        ax.set_ylim(-0.02, 1.02)
        ax.grid(alpha=0.3)
        if k == 0:
            ax.set_ylabel("miss rate, goal in view")
        ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


def pooled_interval(per_controller, replicates, rng):
    """Bootstrap over controllers: (successes, trials) lists; 2.5% and 97.5% quantiles."""
    n = len(per_controller)
    ratios = []
    for _ in range(replicates):
        s = t = 0
        for _ in range(n):
            a, b = per_controller[rng.randrange(n)]
            s += a
            t += b
        ratios.append(s / t if t else math.nan)
    ratios.sort()
    return ratios[int(0.025 * (replicates - 1))], ratios[int(math.ceil(0.975 * (replicates - 1)))]


def goals(args):
    panels = len(args.study)
    fig, axes = plt.subplots(1, panels, figsize=(5.2 * panels, 4.2), squeeze=False, sharey=True)
    rng = random.Random(1)
    for k, folder in enumerate(args.study):
        rows = read_csv(os.path.join(folder, "trials.csv"))
        if not rows:
            fail(f"{folder}/trials.csv has no trials")
        if args.metric not in rows[0]:
            fail(f"{folder}/trials.csv has no column '{args.metric}'")
        ax = axes[0][k]
        conditions = list(dict.fromkeys(r["condition"] for r in rows))
        label = args.label[k] if args.label and k < len(args.label) else os.path.basename(folder)
        print(f"{label}:")
        for ci, cond in enumerate(conditions):
            colour = f"C{ci % 10}"
            sel = [r for r in rows if r["condition"] == cond]
            levels = sorted({r.get(args.factor, "") for r in sel},
                            key=lambda v: -float(v) if v else 0)
            xs, ys, los, his = [], [], [], []
            for level in levels:
                cells = [r for r in sel if r.get(args.factor, "") == level]
                by_controller = {}
                for r in cells:
                    v = float(r[args.metric])
                    if math.isnan(v):
                        continue
                    s, t = by_controller.get(r["controller"], (0, 0))
                    by_controller[r["controller"]] = (s + v, t + 1)
                per = list(by_controller.values())
                s = sum(a for a, _ in per)
                t = sum(b for _, b in per)
                lo, hi = pooled_interval(per, 2000, rng)
                print(f"  {cond:>10} {args.factor}={level or '(config)'}: {s:g}/{t} = "
                      f"{s / t:.3f} [{lo:.3f}, {hi:.3f}] over {len(per)} controllers")
                xs.append(float(level) if level else math.nan)
                ys.append(s / t)
                los.append(lo)
                his.append(hi)
            if len(xs) == 1 and math.isnan(xs[0]):
                ax.axhline(ys[0], linestyle="--", color=colour, label=f"{cond} (no {args.factor})")
                ax.axhspan(los[0], his[0], color=colour, alpha=0.1, linewidth=0)
            else:
                ax.plot(xs, ys, marker="o", color=colour, label=cond)
                ax.fill_between(xs, los, his, color=colour, alpha=0.18, linewidth=0)
        ax.set_title(label, fontsize=10)
        ax.set_xlabel(args.factor)
        ax.set_ylim(-0.02, 1.02)
        ax.grid(alpha=0.3)
        if k == 0:
            ax.set_ylabel(f"share of trials, {args.metric}")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = p.add_subparsers(dest="what", required=True)
    r = sub.add_parser("response")
    r.add_argument("csv", nargs="+")
    r.add_argument("-o", "--out", required=True)
    r.add_argument("--label", nargs="*")
    g = sub.add_parser("goals")
    g.add_argument("study", nargs="+")
    g.add_argument("-o", "--out", required=True)
    g.add_argument("--factor", default="sensors.light_level")
    g.add_argument("--metric", default="scored")
    g.add_argument("--label", nargs="*")
    args = p.parse_args()
    response(args) if args.what == "response" else goals(args)


if __name__ == "__main__":
    main()
