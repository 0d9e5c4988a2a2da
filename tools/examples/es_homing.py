#!/usr/bin/env python3
"""A (1+lambda) evolution strategy over a linear controller in numpy, evolving ball homing
against evoball.VectorBackend (lut), then carried to the bullet backend; draws the paths of the
best controller from every start on both backends (docs/python.md).

  PYTHONPATH=build/ci/python python3 tools/examples/es_homing.py --out docs/python_es_homing.png
"""

import argparse
import time

import numpy as np

import evoball

FEATURES = 10  # ir0..ir7, ball detector, bias


def features(ir, sensors):
    """(n, 10) controller inputs from the (n, 8) IRs and (n, 3) virtual sensors."""
    return np.concatenate([ir, sensors[:, :1], np.ones((len(ir), 1), np.float32)], axis=1)


def levels(weights, x):
    """Wheel levels 0..7 from per-slot weights (n, 2, 10) and inputs (n, 10)."""
    z = np.einsum("nof,nf->no", weights, x)
    return np.clip(np.rint(3.5 + 3.5 * np.tanh(z)), 0, 7).astype(np.int32)


def evaluate(vector, candidates, num_starts, seed):
    """Mean trial fitness of each candidate (c, 2, 10) over every start, run in one
    VectorBackend of c * num_starts slots (slot = candidate * num_starts + start)."""
    c = len(candidates)
    n = c * num_starts
    weights = np.repeat(candidates, num_starts, axis=0)
    starts = np.tile(np.arange(num_starts), c)
    seeds = [evoball.trial_seed(seed, 0, 0, int(i)) for i in starts]  # common random numbers
    a = vector.reset(seeds=seeds, starts=starts)
    fitness = np.full(n, np.nan)
    while np.isnan(fitness).any():
        a = vector.step(levels(weights, features(a["ir"], a["sensors"])))
        ended = (a["terminated"] | a["truncated"]) & np.isnan(fitness)
        fitness[ended] = a["fitness"][ended]
    return fitness.reshape(c, num_starts).mean(axis=1)


def paths(backend, w, num_starts, seed):
    """Robot and ball paths (list of (k, 2) arrays) and fitness per start of one controller."""
    out = []
    for s in range(num_starts):
        o = backend.reset(start=s, seed=evoball.trial_seed(seed, 0, 0, s))
        robot, ball = [o.robot[:2]], [o.ball]
        while not (o.terminated or o.truncated):
            x = features(o.ir[None, :], np.array([[o.ball_detector, 0, 0]], np.float32))
            left, right = levels(w[None], x)[0]
            o = backend.step(int(left), int(right))
            robot.append(o.robot[:2])
            ball.append(o.ball)
        out.append((np.array(robot), np.array(ball), o.fitness))
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", default="configs/ball_homing.yaml")
    p.add_argument("--generations", type=int, default=60)
    p.add_argument("--lam", type=int, default=7, help="offspring per generation")
    p.add_argument("--sigma", type=float, default=0.5, help="initial mutation step")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--out", default="es_homing.png", help="figure (PNG)")
    args = p.parse_args()

    t0 = time.perf_counter()
    config = evoball.load_config(args.config)
    num_starts = len(evoball.Backend(config).starts)
    vector = evoball.VectorBackend(config, (args.lam + 1) * num_starts)
    rng = np.random.default_rng(args.seed)
    parent = np.zeros((2, FEATURES))
    sigma = args.sigma
    steps = 0
    for g in range(args.generations):
        children = parent + sigma * rng.standard_normal((args.lam, 2, FEATURES))
        candidates = np.concatenate([parent[None], children])
        # the parent is re-evaluated with the children on this generation's trial seeds
        f = evaluate(vector, candidates, num_starts, seed=args.seed * 100003 + g)
        steps += vector.n * vector.max_steps
        best = int(np.argmax(f[1:])) + 1
        if f[best] >= f[0]:  # ties move the parent (drift over plateaus)
            parent = candidates[best]
        # the 1/5 success rule: a strictly better child widens the steps, else they shrink
        sigma *= 1.5 ** (1 / 4) if f[best] > f[0] else 1.5 ** (-1 / 16)
        if g % 10 == 0 or g == args.generations - 1:
            print(f"generation {g:3d}: parent {f[0]:6.1f}, best child {f[best]:6.1f}, "
                  f"sigma {sigma:.3f}")
    t_es = time.perf_counter() - t0

    results = {}
    for name in ("lut", "bullet"):
        results[name] = paths(evoball.Backend(config, name), parent, num_starts, args.seed)
        fit = [r[2] for r in results[name]]
        reached = sum(f > 0 for f in fit)
        print(f"{name:6s}: mean fitness {np.mean(fit):6.1f} of {vector.max_steps}, "
              f"ball reached from {reached}/{num_starts} starts")
    print(f"evolution {t_es:.1f} s, total {time.perf_counter() - t0:.1f} s")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 5.0), sharey=True)
    for ax, name in zip(axes, ("lut", "bullet")):
        ax.add_patch(plt.Rectangle((0, 0), 0.8, 0.7, fill=False, lw=1.5))
        for k, (robot, ball, fit) in enumerate(results[name]):
            line, = ax.plot(robot[:, 0], robot[:, 1], lw=1.2, label=f"start {k}: {fit:.0f}")
            ax.plot(robot[0, 0], robot[0, 1], "o", color=line.get_color(), ms=4)
            ax.plot(ball[:, 0], ball[:, 1], ":", color="0.4", lw=0.8)
        ax.add_patch(plt.Circle(results[name][0][1][0], 0.0325, color="y", ec="k"))
        ax.set_aspect("equal")
        ax.set_xlim(-0.02, 0.82)
        ax.set_ylim(-0.02, 0.72)
        ax.set_xlabel("x (m)")
        fit = np.mean([r[2] for r in results[name]])
        ax.set_title(f"{name}: mean fitness {fit:.1f}")
        ax.legend(fontsize=6, loc="upper right")
    axes[0].set_ylabel("y (m)")
    fig.suptitle(f"(1+{args.lam}) ES, linear controller, {args.generations} generations on lut")
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    fig.savefig(args.out, dpi=110, bbox_inches="tight")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
