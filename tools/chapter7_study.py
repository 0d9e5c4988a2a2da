#!/usr/bin/python3
"""Thesis chapter 7's GP-parameter findings re-measured on the current renderer.

  tools/chapter7_study.py [--evoball PATH] [--work runs/chapter7] \
      [--results docs/results/chapter7-sensors] [--seeds 10] [--sensors ball,goal,position] \
      [--open-generations 2000] [--no-open]

Renders the default dataset with OSMesa (configs/datasets/default.yaml, camera.renderer=osmesa),
then trains each virtual sensor under its shipped config (configs/sensors/*.yaml) and under one
change at a time: 16 and 64 pixels instead of 32, EDGE1 switched (on where the shipped config
has it off and off where it has it on), anomalous-image removal (detectors only), one terminal
per pixel instead of the PIXEL function, and the generational loop instead of steady state;
for the ball detector also the thesis's other findings: depth limit 12 against 8, EDGE2 beside
EDGE1, no MAX/MIN terminals, and a cellular 10 x 1 grid.
Every run scores its validation-chosen sensor on the `test` split (11,600 images no training or
selection saw). The figure 7.1 run (population 1,500, tournament 2, no early stop) is capped at
--open-generations generations.

Finished runs (WORK/<sensor>/<condition>/s<seed>/*.report.json) are reused, so an interrupted
study resumes. Writes to RESULTS: runs.csv (one row per run), tables.md (mean +- standard error,
Student's and Welch's two-sided t-tests), open_ended.history.csv and open_ended.png (figure 7.1).
Every number in those files is fixed by the seeds; no timing goes into them (CPU seconds are
printed on stderr and written to WORK/timing.csv).

Needs scipy and matplotlib (Debian: python3-scipy, python3-matplotlib).
"""
import argparse
import csv
import json
import os
import resource
import subprocess
import sys

DATASET_CONFIG = "configs/datasets/default.yaml"
DATASET_SETS = ["camera.renderer=osmesa"]
COMMON_SETS = ["baselines=false", "report_splits=[test]"]

# key: (config, sensor name, detector, EDGE1 in the shipped config, supplementary conditions)
SENSORS = {
    "ball": ("configs/sensors/ball_detector.yaml", "ball_detector", True, False, True),
    "goal": ("configs/sensors/goal_detector.yaml", "goal_detector", True, True, False),
    "position": ("configs/sensors/ball_position.yaml", "ball_position", False, True, False),
}


def conditions(detector, edge1_shipped, supplementary):
    """(name, label, overrides) for one sensor; the first is the shipped config. The
    supplementary ones (ball detector) test the thesis's other parameter findings."""
    c = [("shipped", "shipped config", [])]
    c.append(("pixels16", "16 pixels", ["language.pixels=16"]))
    c.append(("pixels64", "64 pixels", ["language.pixels=64"]))
    if edge1_shipped:
        c.append(("edge1_off", "EDGE1 off", ["language.with_edge1=false"]))
    else:
        c.append(("edge1_on", "EDGE1 on", ["language.with_edge1=true"]))
    if detector:
        c.append(("remove_anomalous", "anomalous images removed", ["remove_anomalous=true"]))
    c.append(("pixel_terminals", "pixel terminals", ["language.pixel_terminals=true"]))
    c.append(("generational", "generational", ["gp.loop=generational"]))
    if supplementary:
        c.append(("depth12", "depth limit 12", ["gp.max_depth_crossover=12"]))
        c.append(("edge1_edge2", "EDGE1 and EDGE2",
                  ["language.with_edge1=true", "language.with_edge2=true"]))
        c.append(("no_minmax", "no MAX/MIN", ["language.with_minmax=false"]))
        c.append(("cellular", "cellular 10 x 1",
                  ["gp.cellular.enabled=true", "gp.cellular.width=10", "gp.cellular.height=1"]))
    return c


def comparisons(detector, edge1_shipped, supplementary):
    """(thesis finding, condition A, condition B, thesis says) rows, A against B."""
    edge = ("shipped", "edge1_off") if edge1_shipped else ("edge1_on", "shipped")
    rows = [
        ("32 against 16 pixels", "shipped", "pixels16", "32 significantly better"),
        ("64 against 32 pixels", "pixels64", "shipped", "no difference"),
        ("EDGE1 on against off", edge[0], edge[1], "EDGE1 significantly better (to 87%)"),
    ]
    if detector:
        rows.append(("anomalous images removed against kept", "remove_anomalous", "shipped",
                     "removal significantly better, about +2 points"))
    rows.append(("PIXEL function against pixel terminals", "shipped", "pixel_terminals",
                 "PIXEL significantly better (training the same)"))
    rows.append(("steady state against generational", "shipped", "generational",
                 "steady state significantly better"))
    if supplementary:
        rows.append(("depth limit 12 against 8", "depth12", "shipped",
                     "no significant increase beyond 8"))
        rows.append(("EDGE1 and EDGE2 against EDGE1 alone", "edge1_edge2", "edge1_on",
                     "no significant improvement"))
        rows.append(("MAX/MIN against none (table 7.1)", "shipped", "no_minmax",
                     "0.92-0.97 against 0.81-0.85 (ball and background images only)"))
        rows.append(("cellular 10 x 1 against one population", "cellular", "shipped",
                     "no significant increase"))
    return rows


class Runner:
    def __init__(self, evoball, work):
        self.evoball = evoball
        self.work = work
        self.timing = []

    def run(self, args, tag):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        cmd = ["nice", "-n", "10", self.evoball] + args
        done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if done.returncode != 0:
            sys.exit(f"failed ({done.returncode}): {' '.join(cmd)}\n{done.stdout}")
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        self.timing.append((tag, cpu))
        print(f"{tag}: {cpu:.1f} s CPU", file=sys.stderr)

    def write_timing(self):
        with open(os.path.join(self.work, "timing.csv"), "a") as f:
            for tag, cpu in self.timing:
                f.write(f"{tag},{cpu:.2f}\n")


def train(runner, dataset, config, name, out, seed, sets, threads):
    report = os.path.join(out, name + ".report.json")
    if not os.path.exists(report):
        args = ["sensor", "train", config, "--dataset", dataset, "--out", out, "--seed",
                str(seed), "--threads", str(threads)]
        for s in COMMON_SETS + sets:
            args += ["--set", s]
        runner.run(args, out)
    with open(report) as f:
        r = json.load(f)
    with open(os.path.join(out, name + ".history.csv")) as f:
        history = list(csv.DictReader(f))
    test = r["report_splits"]["test"]
    return {
        "test": test["score"],
        "test_images": test["images"],
        "validation_chosen": r["validation_fitness"],
        "train_chosen": r["train_fitness"],
        "generation_chosen": r["generation_chosen"],
        "generations_run": r["generations_run"],
        # the thesis's measure: the last population's best, scored on the validation set
        "validation_last_best": float(history[-1]["validation"]),
        "train_last_best": float(history[-1]["train_best"]),
        "train_images": r["train_images"],
        "anomalous_flagged": len(r.get("anomalous", {}).get("images", [])),
        "anomalous_by_category": r.get("anomalous", {}).get("per_category", {}),
        "by_category": {c: v["accuracy"] for c, v in test.get("by_category", {}).items()},
        "category_images": {c: v["images"] for c, v in test.get("by_category", {}).items()},
    }


def mean_se(xs):
    import statistics
    m = statistics.fmean(xs)
    se = statistics.stdev(xs) / len(xs) ** 0.5 if len(xs) > 1 else float("nan")
    return m, se


def ttests(a, b):
    """Two-sided Student (pooled variance) and Welch p values; None when both samples are
    constant (no variance to test against)."""
    from scipy import stats
    if len(set(a)) == 1 and len(set(b)) == 1:
        return None, None
    return (float(stats.ttest_ind(a, b, equal_var=True).pvalue),
            float(stats.ttest_ind(a, b, equal_var=False).pvalue))


def fmt_p(p):
    if p is None:
        return "n/a (no variance)"
    return f"{p:.2g}" if p < 0.001 else f"{p:.3f}"


def verdict(diff, p):
    if p is None or p >= 0.05:
        return "no significant difference"
    return "A significantly better" if diff > 0 else "B significantly better"


def tables(results, seeds, sensors):
    out = []
    for key in sensors:
        config, name, detector, edge1, extra = SENSORS[key]
        metric = "proportion correct" if detector else "rank correlation |r|"
        out.append(f"### {name} ({config}), {len(seeds)} seeds, test split ({metric})\n")
        out.append("| condition | test, mean +- s.e. | test min-max | validation (chosen) "
                   "| thesis measure: last population's best on validation | training "
                   "(chosen) | generations run (median) |")
        out.append("|---|---|---|---|---|---|---|")
        for cond, label, _ in conditions(detector, edge1, extra):
            rs = [results[(key, cond, s)] for s in seeds]
            t = [r["test"] for r in rs]
            v = [r["validation_chosen"] for r in rs]
            vl = [r["validation_last_best"] for r in rs]
            tr = [r["train_chosen"] for r in rs]
            g = sorted(r["generations_run"] for r in rs)
            m, se = mean_se(t)
            out.append(f"| {label} | **{m:.4f} +- {se:.4f}** | {min(t):.4f}-{max(t):.4f} "
                       f"| {mean_se(v)[0]:.4f} | {mean_se(vl)[0]:.4f} | {mean_se(tr)[0]:.4f} "
                       f"| {g[len(g) // 2]} |")
        out.append("")
        if detector:
            shipped = [results[(key, "shipped", s)] for s in seeds]
            cats = list(shipped[0]["by_category"])
            out.append("Shipped config, test accuracy by image category (mean over the seeds; "
                       "images in the test split):\n")
            out.append("| " + " | ".join(f"{c} ({shipped[0]['category_images'][c]})"
                                         for c in cats) + " |")
            out.append("|" + "---|" * len(cats))
            out.append("| " + " | ".join(
                f"{mean_se([r['by_category'][c] for r in shipped])[0]:.4f}" for c in cats) + " |")
            out.append("")
            flagged = [results[(key, "remove_anomalous", s)] for s in seeds]
            counts = sorted(r["anomalous_flagged"] for r in flagged)
            out.append(f"Anomalous training images (misclassified by >= 75% of the final "
                       f"population, first run): {counts[0]}-{counts[-1]} of 1000 per seed "
                       f"(median {counts[len(counts) // 2]}); over the {len(seeds)} seeds "
                       + ", ".join(f"{c} {sum(r['anomalous_by_category'].get(c, 0) for r in flagged)}"
                                   for c in cats) + ".\n")
        out.append("| thesis finding | A | B | test mean A - B | Student p | Welch p | here "
                   "(p < 0.05, Student) | thesis |")
        out.append("|---|---|---|---|---|---|---|---|")
        labels = {c: l for c, l, _ in conditions(detector, edge1, extra)}
        for finding, a, b, thesis in comparisons(detector, edge1, extra):
            if not detector:
                thesis = f"not tested (the detectors: {thesis})"
            ta = [results[(key, a, s)]["test"] for s in seeds]
            tb = [results[(key, b, s)]["test"] for s in seeds]
            diff = mean_se(ta)[0] - mean_se(tb)[0]
            ps, pw = ttests(ta, tb)
            out.append(f"| {finding} | {labels[a]} | {labels[b]} | {diff:+.4f} | {fmt_p(ps)} "
                       f"| {fmt_p(pw)} | {verdict(diff, ps)} | {thesis} |")
        if detector:
            ta = [results[(key, "pixel_terminals", s)]["train_chosen"] for s in seeds]
            tb = [results[(key, "shipped", s)]["train_chosen"] for s in seeds]
            diff = mean_se(tb)[0] - mean_se(ta)[0]
            ps, pw = ttests(tb, ta)
            out.append(f"| training fitness (chosen sensor), PIXEL against pixel terminals "
                       f"| {labels['shipped']} | pixel terminals | {diff:+.4f} | {fmt_p(ps)} "
                       f"| {fmt_p(pw)} | {verdict(diff, ps)} | the same |")
        out.append("")
    return "\n".join(out) + "\n"


def open_ended(runner, dataset, work, results_dir, generations, threads):
    config, name = SENSORS["ball"][0], SENSORS["ball"][1]
    out = os.path.join(work, f"open_ended_g{generations}")
    sets = ["patience=0", "gp.population=1500", "gp.tournament=2",
            f"gp.generations={generations}"]
    r = train(runner, dataset, config, name, out, 1, sets, threads)
    src = os.path.join(out, name + ".history.csv")
    with open(src) as f:
        text = f.read()
    rows = list(csv.DictReader(text.splitlines()))
    # seconds are wall time: left out so that the file is fixed by the seed
    with open(os.path.join(results_dir, "open_ended.history.csv"), "w") as f:
        f.write("generation,train_best,train_mean,validation,mean_size\n")
        for row in rows:
            f.write(f"{row['generation']},{row['train_best']},{float(row['train_mean']):.6f},"
                    f"{row['validation']},{float(row['mean_size']):.3f}\n")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    gen = [int(x["generation"]) for x in rows]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(gen, [float(x["train_best"]) for x in rows], label="training (best of population)")
    ax.plot(gen, [float(x["validation"]) for x in rows],
            label="validation (the same individual)")
    ax.axhline(r["test"], color="gray", linestyle="--",
               label=f"test, sensor chosen on validation ({r['test']:.4f})")
    ax.set_xlabel("generation (population-size steady-state events)")
    ax.set_ylabel("proportion correct")
    ax.set_title("Ball detector, population 1,500, tournament 2, no early stop (seed 1)")
    ax.legend(loc="lower right")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(results_dir, "open_ended.png"), dpi=120,
                metadata={"Software": None})
    return r, rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--evoball", default=os.environ.get("EVOBALL", "evoball"))
    ap.add_argument("--work", default="runs/chapter7")
    ap.add_argument("--results", default="docs/results/chapter7-sensors")
    ap.add_argument("--seeds", type=int, default=10, help="seeds 1..N per condition")
    ap.add_argument("--sensors", default="ball,goal,position")
    ap.add_argument("--open-generations", type=int, default=2000)
    ap.add_argument("--no-open", action="store_true", help="skip the figure 7.1 run")
    ap.add_argument("--threads", type=int, default=1)
    a = ap.parse_args()
    sensors = [s for s in a.sensors.split(",") if s]
    for s in sensors:
        if s not in SENSORS:
            sys.exit(f"--sensors: unknown sensor '{s}' (ball, goal, position)")
    if a.seeds < 2:
        sys.exit("--seeds: at least 2 seeds are needed for a t-test")
    os.makedirs(a.work, exist_ok=True)
    os.makedirs(a.results, exist_ok=True)
    runner = Runner(a.evoball, a.work)
    dataset = os.path.join(a.work, "dataset")
    if not os.path.exists(os.path.join(dataset, "dataset.json")):
        args = ["dataset", DATASET_CONFIG, "--out", dataset, "--threads", str(a.threads),
                "--force"]
        for s in DATASET_SETS:
            args += ["--set", s]
        runner.run(args, dataset)
    seeds = list(range(1, a.seeds + 1))
    results = {}
    for key in sensors:
        config, name, detector, edge1, extra = SENSORS[key]
        for cond, _, sets in conditions(detector, edge1, extra):
            for s in seeds:
                out = os.path.join(a.work, key, cond, f"s{s}")
                results[(key, cond, s)] = train(runner, dataset, config, name, out, s, sets,
                                                a.threads)
    fields = ["sensor", "condition", "seed", "test", "test_images", "validation_chosen",
              "train_chosen", "generation_chosen", "generations_run", "validation_last_best",
              "train_last_best", "train_images", "anomalous_flagged"]
    with open(os.path.join(a.results, "runs.csv"), "w") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(fields)
        for (key, cond, s), r in results.items():
            w.writerow([SENSORS[key][1], cond, s] + [r[k] for k in fields[3:]])
    text = tables(results, seeds, sensors)
    if not a.no_open:
        r, rows = open_ended(runner, dataset, a.work, a.results, a.open_generations, a.threads)
        best_v = max(rows, key=lambda x: float(x["validation"]))
        last = rows[-1]
        text += (f"### Figure 7.1: open-ended run (ball detector, seed 1, population 1,500, "
                 f"tournament 2, patience 0, {last['generation']} generations)\n\n"
                 f"| measure | value |\n|---|---|\n"
                 f"| training, best of generation 0 / last | {float(rows[0]['train_best']):.4f}"
                 f" / {float(last['train_best']):.4f} |\n"
                 f"| validation of that individual, generation 0 / last "
                 f"| {float(rows[0]['validation']):.4f} / {float(last['validation']):.4f} |\n"
                 f"| highest validation (generation) | {float(best_v['validation']):.4f} "
                 f"({best_v['generation']}) |\n"
                 f"| test, sensor chosen on validation | {r['test']:.4f} |\n"
                 f"| mean tree size, last generation | {float(last['mean_size']):.1f} |\n")
    with open(os.path.join(a.results, "tables.md"), "w") as f:
        f.write(text)
    runner.write_timing()
    total = sum(c for _, c in runner.timing)
    print(f"total {total:.0f} s CPU in {len(runner.timing)} new commands", file=sys.stderr)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
