#!/usr/bin/python3
"""Thesis 7.1.1's two remaining GP-parameter findings, on the chapter 7 study's dataset:

- "Trees deeper than ... 14 levels give no significant increase in performance for ... goal
  detectors": the goal detector (configs/sensors/goal_detector.yaml, depth limit 14) at depth
  limits 14, 18 and 22 (gp.max_depth_crossover), Student's (and Welch's) two-sided t-test of
  18 and of 22 against 14;
- "The probability that a selected individual will undergo crossover at any node, crossover at a
  function node, copying and mutation were varied over all combinations of {0.0, 0.2, 0.4},
  {0.0, 0.2, 0.4} and {0.1, 0.3, 0.5} respectively, with the mutation rate set so as to make the
  sum of probabilities 1.0. The performance was largely insensitive to these": the ball detector
  (configs/sensors/ball_detector.yaml) at every combination whose mutation probability is not
  negative (23 of the 27; the other four sum to more than 1), and at the shipped
  0.2 / 0.15 / 0.15 / 0.5; a one-way ANOVA over the 23 settings and each setting against the
  shipped one (Student, uncorrected as in the thesis, and with Holm's correction).

Every run is `evoball sensor train` with --seed 1..N and `--set baselines=false --set
report_splits=[test]` (as tools/chapter7_study.py), scored on the test split (11,600 images that
no training or selection saw) with the sensor chosen on the validation set.

usage: depth_operators.py [--evoball PATH] [--work runs/chapter7-extra]
                          [--results docs/results/chapter7-sensors] [--seeds 10]
Writes RESULTS/depth_operators.csv (one row per run) and RESULTS/depth_operators.md (tables);
finished runs in WORK are reused. Needs scipy.
"""
import argparse
import csv
import itertools
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                                "tools"))
import chapter7_study as c7  # noqa: E402

GOAL = ("configs/sensors/goal_detector.yaml", "goal_detector")
BALL = ("configs/sensors/ball_detector.yaml", "ball_detector")
DEPTHS = (14, 18, 22)
SHIPPED_OPS = (0.2, 0.15, 0.15, 0.5)


def operator_grid():
    """(crossover_any, crossover_function, copy, mutation) of the thesis's grid, mutation >= 0."""
    grid = []
    for a, b, c in itertools.product((0.0, 0.2, 0.4), (0.0, 0.2, 0.4), (0.1, 0.3, 0.5)):
        m = round(1.0 - a - b - c, 10)
        if m >= 0.0:
            grid.append((a, b, c, m))
    return grid


def ops_name(ops):
    return "ops_" + "_".join(f"{p:.2f}" for p in ops)


def ops_sets(ops):
    keys = ("gp.crossover_any", "gp.crossover_function", "gp.copy", "gp.mutation")
    return [f"{k}={p:g}" for k, p in zip(keys, ops)]


def holm(ps):
    order = sorted(range(len(ps)), key=lambda i: ps[i])
    adjusted = [0.0] * len(ps)
    running = 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (len(ps) - rank) * ps[i]))
        adjusted[i] = running
    return adjusted


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--evoball", default=os.environ.get("EVOBALL", "evoball"))
    ap.add_argument("--work", default="runs/chapter7-extra")
    ap.add_argument("--results", default="docs/results/chapter7-sensors")
    ap.add_argument("--seeds", type=int, default=10)
    a = ap.parse_args()
    from scipy import stats
    os.makedirs(a.work, exist_ok=True)
    runner = c7.Runner(a.evoball, a.work)
    dataset = os.path.join(a.work, "dataset")
    if not os.path.exists(os.path.join(dataset, "dataset.json")):
        args = ["dataset", c7.DATASET_CONFIG, "--out", dataset, "--threads", "1", "--force"]
        for s in c7.DATASET_SETS:
            args += ["--set", s]
        runner.run(args, dataset)
    seeds = list(range(1, a.seeds + 1))
    rows = []
    scores = {}
    plan = [("goal", f"depth{d}", GOAL, [f"gp.max_depth_crossover={d}"]) for d in DEPTHS]
    plan += [("ball", ops_name(o), BALL, ops_sets(o)) for o in [SHIPPED_OPS] + operator_grid()]
    for sensor, cond, (config, name), sets in plan:
        for s in seeds:
            out = os.path.join(a.work, sensor, cond, f"s{s}")
            r = c7.train(runner, dataset, config, name, out, s, sets, 1)
            scores[(cond, s)] = r["test"]
            scores[(cond, s, "last")] = r["validation_last_best"]
            scores[(cond, s, "train")] = r["train_last_best"]
            rows.append([name, cond, s, r["test"], r["validation_chosen"], r["train_chosen"],
                         r["generations_run"]])
    with open(os.path.join(a.results, "depth_operators.csv"), "w") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["sensor", "condition", "seed", "test", "validation_chosen", "train_chosen",
                    "generations_run"])
        w.writerows(rows)

    def col(cond, *what):
        return [scores[(cond, s) + what] for s in seeds]

    out = [f"### Goal detector: depth limit ({len(seeds)} seeds, test split, proportion correct)\n",
           "| depth limit | test, mean +- s.e. | min-max | against 14: difference | Student p "
           "| Welch p | thesis measure: last population's best on validation (Student p against "
           "14) | training, last population's best |", "|---|---|---|---|---|---|---|---|"]
    base = col("depth14")
    for d in DEPTHS:
        t = col(f"depth{d}")
        m, se = c7.mean_se(t)
        last, train = col(f"depth{d}", "last"), col(f"depth{d}", "train")
        tail = (f"{c7.mean_se(last)[0]:.4f}"
                + ("" if d == 14 else f" ({c7.fmt_p(c7.ttests(last, col('depth14', 'last'))[0])})")
                + f" | {c7.mean_se(train)[0]:.4f} |")
        if d == 14:
            out.append(f"| {d} (shipped) | {m:.4f} +- {se:.4f} | {min(t):.4f}-{max(t):.4f} | "
                       "- | - | - | " + tail)
        else:
            ps, pw = c7.ttests(t, base)
            out.append(f"| {d} | {m:.4f} +- {se:.4f} | {min(t):.4f}-{max(t):.4f} | "
                       f"{m - c7.mean_se(base)[0]:+.4f} | {c7.fmt_p(ps)} | {c7.fmt_p(pw)} | "
                       + tail)
    grid = operator_grid()
    shipped = col(ops_name(SHIPPED_OPS))
    ps = [c7.ttests(col(ops_name(o)), shipped)[0] for o in grid]
    ps_num = [1.0 if p is None else p for p in ps]
    adj = holm(ps_num)
    out += ["", f"### Ball detector: operator probabilities ({len(seeds)} seeds, test split, "
            "proportion correct)\n",
            "| crossover any | crossover function | copy | mutation | test, mean +- s.e. | "
            "against shipped: difference | Student p | Holm p |", "|---|---|---|---|---|---|---|---|"]
    m0 = c7.mean_se(shipped)[0]
    out.append(f"| 0.2 | 0.15 | 0.15 | 0.5 (shipped) | {m0:.4f} +- {c7.mean_se(shipped)[1]:.4f} "
               "| - | - | - |")
    means = []
    for o, p, h in zip(grid, ps, adj):
        m, se = c7.mean_se(col(ops_name(o)))
        means.append(m)
        out.append(f"| {o[0]:g} | {o[1]:g} | {o[2]:g} | {o[3]:g} | {m:.4f} +- {se:.4f} | "
                   f"{m - m0:+.4f} | {c7.fmt_p(p)} | {c7.fmt_p(h)} |")
    anova = stats.f_oneway(*[col(ops_name(o)) for o in grid])
    kruskal = stats.kruskal(*[col(ops_name(o)) for o in grid])
    low = sum(1 for p, m in zip(ps_num, means) if p < 0.05 and m < m0)
    high = sum(1 for p, m in zip(ps_num, means) if p < 0.05 and m > m0)
    out += ["", f"Over the {len(grid)} grid settings: means {min(means):.4f}-{max(means):.4f} "
            f"(spread {max(means) - min(means):.4f}); one-way ANOVA F = {anova.statistic:.2f}, "
            f"p = {c7.fmt_p(float(anova.pvalue))}; Kruskal-Wallis p = "
            f"{c7.fmt_p(float(kruskal.pvalue))}. Against the shipped setting (Student, p < 0.05, "
            f"uncorrected): {low} settings worse, {high} better; after Holm over the "
            f"{len(grid)}: {sum(1 for h in adj if h < 0.05)}."]
    text = "\n".join(out) + "\n"
    with open(os.path.join(a.results, "depth_operators.md"), "w") as f:
        f.write(text)
    runner.write_timing()
    total = sum(c for _, c in runner.timing)
    print(f"total {total:.0f} s CPU in {len(runner.timing)} new commands", file=sys.stderr)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
