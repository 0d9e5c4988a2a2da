#!/usr/bin/python3
"""Controller tree evaluations to convergence, monolithic against hierarchical (thesis 8.7).

The thesis: "Comparison of the number of controller tree evaluations before convergence,
considering the evolution required for the arbitrator's primitives also, gives approximately
10^6 against 10^5 in favour of the hierarchical approach", a tree evaluation count being "the
product of population size, generations and time steps" (its footnote 10).

Definitions used here (from the runs' stats.csv, training fitness, so in-sample):
- a run's convergence generation is the first generation whose best training fitness reaches
  95% of the highest best training fitness of the run;
- its evaluations to convergence are the cumulative `evaluations` of stats.csv up to and
  including that generation (the best-of-run re-selection is not counted);
- its tree evaluations (controller steps) are evaluations x trials per evaluation x T, the trial
  length in control steps: an upper bound, since a trial can end early (a goal, all sectors).

The hierarchy's cost is the sum of its three evolutions: the spiralling primitive
(configs/ball_spiralling.yaml), the pushing primitive (configs/ball_pushing.yaml) and the
arbitrator (the 40 x 40 cell of fig-8-12, the thesis's 8.6 setting); the monolithic's is its
400 x 100 cell (the thesis's 8.7 setting). Per part the median over that part's seeds.

Usage: convergence.py > docs/results/fig-8-12/convergence/tables.md   (run from the repository
root; reads only shipped files)
"""
import csv
import pathlib
import statistics

import yaml

LEVEL = 0.95
STRICT = 0.99  # a stricter level, to show how much the counts depend on the choice
ROOT = pathlib.Path(".")
PARTS = [
    # (name, config the runs were evolved with, folder of s<seed>/stats.csv)
    ("spiralling primitive (shipped config, 4 islands of 400 x 100)", "configs/ball_spiralling.yaml",
     "docs/results/spiralling-search/table-8-2/study/runs/shipped"),
    ("pushing primitive (shipped config, 30 x 50)", "configs/ball_pushing.yaml",
     "docs/results/fig-8-12/convergence/pushing"),
    ("arbitrator, hierarchy 40 x 40", "configs/push_to_goal_hierarchical.yaml",
     "docs/results/fig-8-12/study-hierarchical/runs/hier-40x40"),
    ("arbitrator, hierarchy 400 x 100", "configs/push_to_goal_hierarchical.yaml",
     "docs/results/fig-8-12/study-hierarchical/runs/hier-400x100"),
    ("monolithic 40 x 40", "configs/push_to_goal_monolithic.yaml",
     "docs/results/fig-8-12/study-monolithic/runs/mono-40x40"),
    ("monolithic 400 x 100", "configs/push_to_goal_monolithic.yaml",
     "docs/results/fig-8-12/study-monolithic/runs/mono-400x100"),
]


def TrialShape(config):
    """(trials per evaluation, steps per trial) of a config's trials: section."""
    trials = yaml.safe_load((ROOT / config).read_text())["trials"]
    return len(trials["starts"]) * trials.get("repeats", 1), trials["steps"]


def Run(path, level=LEVEL):
    """(evaluations to convergence, total evaluations, convergence generation) of one run."""
    rows = list(csv.DictReader(path.open()))
    best = [float(r["best"]) for r in rows]
    evaluations = [int(r["evaluations"]) for r in rows]
    target = level * max(best)
    generation = next(g for g, b in enumerate(best) if b >= target)
    return sum(evaluations[:generation + 1]), sum(evaluations), generation


def Seed(path):
    return int(path.parent.name[1:])


def main():
    print(f"Convergence: the first generation whose best training fitness reaches {LEVEL:.0%} of "
          "the run's highest (in-sample). Tree evaluations = evaluations x trials x T (an upper "
          "bound).\n")
    print("| part | config | seeds | trials x T per evaluation | convergence generation, median "
          "(min-max) | evaluations to convergence, median (min-max) | evaluations per run, "
          "median | tree evaluations to convergence, median |")
    print("|---|---|---|---|---|---|---|---|")
    medians = {}
    for name, config, folder in PARTS:
        runs = sorted((ROOT / folder).glob("s*/stats.csv"), key=Seed)
        trials, steps = TrialShape(config)
        results = [Run(p) for p in runs]
        conv = [r[0] for r in results]
        total = [r[1] for r in results]
        gens = [r[2] for r in results]
        trees = statistics.median(conv) * trials * steps
        medians[name] = trees
        print(f"| {name} | `{config}` | {len(runs)} | {trials} x {steps} | "
              f"{statistics.median(gens):g} ({min(gens)}-{max(gens)}) | "
              f"{statistics.median(conv):,.0f} ({min(conv):,}-{max(conv):,}) | "
              f"{statistics.median(total):,.0f} | {trees:.2e} |")
    strict = {}
    for name, config, folder in PARTS:
        trials, steps = TrialShape(config)
        conv = [Run(p, STRICT)[0] for p in (ROOT / folder).glob("s*/stats.csv")]
        strict[name] = statistics.median(conv) * trials * steps
    print()
    print(f"| approach | tree evaluations to convergence, medians summed ({LEVEL:.0%} level) | "
          f"the same at the {STRICT:.0%} level |")
    print("|---|---|---|")
    for arbitrator in (PARTS[2][0], PARTS[3][0]):
        total = [m[PARTS[0][0]] + m[PARTS[1][0]] + m[arbitrator] for m in (medians, strict)]
        print(f"| hierarchy: spiralling + pushing + {arbitrator} | {total[0]:.2e} | "
              f"{total[1]:.2e} |")
    for mono in (PARTS[4][0], PARTS[5][0]):
        print(f"| {mono} | {medians[mono]:.2e} | {strict[mono]:.2e} |")
    seed6 = Run(ROOT / PARTS[0][2] / "s6" / "stats.csv")
    trials, steps = TrialShape(PARTS[0][1])
    print(f"\nThe spiralling primitive the hierarchy uses (`configs/primitives/spiralling_s6.txt`, "
          f"seed 6): converged at generation {seed6[2]} after {seed6[0]:,} evaluations, "
          f"{seed6[0] * trials * steps:.2e} tree evaluations.")


if __name__ == "__main__":
    main()
