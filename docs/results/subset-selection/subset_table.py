#!/usr/bin/python3
"""Tables of docs/results/subset-selection from the study folder of
configs/studies/subset_selection.yaml.

Per evolve block (subset2, subset4, all8: trials.subset_starts 2, 4, 0) over its controllers
(the best-of-runs, re-selection off, so each is the evolution's best individual):

- held-out fitness: the mean trial fitness over the study's 8 starts x 9 repeats;
- held-out success: the share of those trials that reached the ball;
- held-out mean_of_min: the training combination on held-out trials, the mean over the 8 starts
  and the 3 groups of 3 repeats (repeats 0-2, 3-5, 6-8) of the group's worst trial;
- training fitness: the run's highest `best` in stats.csv (the individual's own evaluation
  trials: its generation's subset of starts x 3 repeats);
- gap: training fitness - held-out mean_of_min (the over-estimate of the final best);
- jitter of the best: generations (of 50) in which stats.csv's `best` fell;
- jitter of the mean: the root mean square of the generation-to-generation change of stats.csv's
  population `mean` training fitness (generations 1-50);
- evaluation noise: for every controller of the study, the sd of its training fitness over
  every possible evaluation with k starts (each subset of k of the 8 starts, each start with one
  of its 3 held-out groups of 3 repeats, mean_of_min), for k = 2, 4, 8: the noise one fitness
  evaluation carries at each subset size, with the repeats' noise alone at k = 8.

Means over the block's controllers with 95% percentile-bootstrap intervals over controllers
(2,000 resamples, random.Random(8101)); differences from all8 resample both blocks.

usage: subset_table.py STUDY_DIR
"""
import csv
import itertools
import math
import os
import random
import statistics
import sys
from collections import defaultdict

BLOCKS = [("subset2", 2), ("subset4", 4), ("all8", 8)]
REPLICATES = 2000


def bootstrap(values, rng):
    means = []
    for _ in range(REPLICATES):
        means.append(statistics.fmean(rng.choice(values) for _ in values))
    means.sort()
    return means[int(0.025 * REPLICATES)], means[int(0.975 * REPLICATES) - 1]


def bootstrap_difference(a, b, rng):
    diffs = []
    for _ in range(REPLICATES):
        diffs.append(
            statistics.fmean(rng.choice(a) for _ in a) - statistics.fmean(rng.choice(b) for _ in b))
    diffs.sort()
    return diffs[int(0.025 * REPLICATES)], diffs[int(0.975 * REPLICATES) - 1]


def read_stats(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [float(r["best"]) for r in rows], [float(r["mean"]) for r in rows]


def group_mins(trials):
    """{start: [min of repeats 0-2, 3-5, 6-8]} of one controller's held-out trials."""
    by_start = defaultdict(dict)
    for r in trials:
        by_start[int(r["start"])][int(r["repeat"])] = float(r["fitness"])
    mins = {}
    for s, reps in by_start.items():
        assert len(reps) == 9, "the study runs 9 repeats per start"
        mins[s] = [min(reps[g * 3 + i] for i in range(3)) for g in range(3)]
    return mins


def evaluation_sd(mins, k):
    values = []
    for subset in itertools.combinations(sorted(mins), k):
        for groups in itertools.product(range(3), repeat=k):
            values.append(statistics.fmean(mins[s][g] for s, g in zip(subset, groups)))
    return statistics.pstdev(values)


def fmt(m, ci, digits=1):
    return f"{m:.{digits}f} [{ci[0]:.{digits}f}, {ci[1]:.{digits}f}]"


def main():
    study = sys.argv[1]
    with open(os.path.join(study, "trials.csv")) as f:
        rows = list(csv.DictReader(f))
    by_controller = defaultdict(list)
    for r in rows:
        by_controller[r["controller"]].append(r)
    per = {}
    for controller, trials in by_controller.items():
        block = controller.split("/")[1]
        best, mean = read_stats(os.path.join(study, os.path.dirname(controller), "stats.csv"))
        mins = group_mins(trials)
        held_mom = statistics.fmean(m for g in mins.values() for m in g)
        steps = [mean[g] - mean[g - 1] for g in range(1, len(mean))]
        per[controller] = {
            "block": block,
            "fitness": statistics.fmean(float(r["fitness"]) for r in trials),
            "success": statistics.fmean(float(r["success"]) for r in trials),
            "held_mom": held_mom,
            "training": max(best),
            "gap": max(best) - held_mom,
            "best_falls": sum(best[g] < best[g - 1] for g in range(1, len(best))),
            "mean_jitter": math.sqrt(statistics.fmean(d * d for d in steps)),
            "sd": {k: evaluation_sd(mins, k) for k in (2, 4, 8)},
        }
    rng = random.Random(8101)
    print("| training starts per generation | controllers | held-out fitness | held-out success "
          "| held-out mean_of_min | training fitness (in-sample) | gap: training - held-out "
          "mean_of_min | generations the best fell | RMS change of the population mean |")
    print("|---|---|---|---|---|---|---|---|---|")
    values = {}
    for block, k in BLOCKS:
        cs = [c for c in sorted(per) if per[c]["block"] == block]
        row = [f"{k} ({block})", str(len(cs))]
        for key, digits in [("fitness", 1), ("success", 3), ("held_mom", 1), ("training", 1),
                            ("gap", 1)]:
            v = [per[c][key] for c in cs]
            values[(block, key)] = v
            row.append(fmt(statistics.fmean(v), bootstrap(v, rng), digits))
        row.append(str(sum(per[c]["best_falls"] for c in cs)))
        v = [per[c]["mean_jitter"] for c in cs]
        values[(block, "mean_jitter")] = v
        row.append(fmt(statistics.fmean(v), bootstrap(v, rng), 2))
        print("| " + " | ".join(row) + " |")
    print()
    print("Differences from all8 (block mean - all8 mean, 95% bootstrap interval):")
    print()
    print("| training starts | held-out fitness | held-out success | gap | RMS change of the "
          "population mean |")
    print("|---|---|---|---|---|")
    for block, k in BLOCKS[:2]:
        row = [f"{k} ({block})"]
        for key, digits in [("fitness", 1), ("success", 3), ("gap", 1), ("mean_jitter", 2)]:
            a, b = values[(block, key)], values[("all8", key)]
            row.append(fmt(statistics.fmean(a) - statistics.fmean(b),
                           bootstrap_difference(a, b, rng), digits))
        print("| " + " | ".join(row) + " |")
    print()
    print("Evaluation noise: sd of one training evaluation (mean_of_min) over every subset of k "
          "starts and repeat group, on held-out trials; mean over the controllers of each block:")
    print()
    print("| controllers | k = 2 | k = 4 | k = 8 |")
    print("|---|---|---|---|")
    for block, _ in BLOCKS + [("all", 0)]:
        cs = [c for c in sorted(per) if block == "all" or per[c]["block"] == block]
        row = [f"{block} ({len(cs)})"]
        for k in (2, 4, 8):
            v = [per[c]["sd"][k] for c in cs]
            row.append(fmt(statistics.fmean(v), bootstrap(v, rng), 1))
        print("| " + " | ".join(row) + " |")
    print()
    print("Per controller:")
    print()
    print("| controller | held-out fitness | success | held-out mean_of_min | training | gap |")
    print("|---|---|---|---|---|---|")
    for c in sorted(per, key=lambda c: ([b for b, _ in BLOCKS].index(per[c]["block"]), c)):
        p = per[c]
        print(f"| {c} | {p['fitness']:.1f} | {p['success']:.3f} | {p['held_mom']:.1f} "
              f"| {p['training']:.1f} | {p['gap']:.1f} |")


if __name__ == "__main__":
    main()
