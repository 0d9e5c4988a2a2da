#!/usr/bin/env python3
"""Costs of the Python module on one core (run under `taskset -c 0`), each the median of
--repetitions runs (docs/python.md, "Speed"):

  1. VectorBackend (lut, 64 slots) stepped with a numpy linear controller in the loop: env-steps
     per second, counting the numpy work (features, matrix product, levels);
  2. Backend.step from Python against the same step in C++ (VectorBackend of 1024 slots, one
     call, per slot): the per-call overhead, microseconds;
  3. Camera.render_batch frames per second (still, and spinning at 360 deg/s), to compare with
     `evoball bench render`.

  PYTHONPATH=build/ci/python taskset -c 0 python3 bench/python/bench_python.py [--cpu]
"""

import argparse
import statistics
import time

import numpy as np

import evoball


CPU = False  # --cpu: rates per CPU second of this process (steadier on a shared machine)


def median_rate(fn, count, repetitions):
    """Median of count / seconds (wall, or CPU with --cpu) over repetitions calls of fn()."""
    clock = time.process_time if CPU else time.perf_counter
    rates = []
    for _ in range(repetitions):
        t0 = clock()
        fn()
        rates.append(count / (clock() - t0))
    return statistics.median(rates)


def bench_vector(config, n, steps, repetitions):
    vector = evoball.VectorBackend(config, n)
    w = np.random.default_rng(1).standard_normal((2, 10)).astype(np.float32) * 0.5
    ones = np.ones((n, 1), np.float32)
    state = {"a": vector.reset(seeds=1)}

    def run():
        a = state["a"]
        for _ in range(steps):
            x = np.concatenate([a["ir"], a["sensors"][:, :1], ones], axis=1)
            z = x @ w.T
            cmd = np.clip(np.rint(3.5 + 3.5 * np.tanh(z)), 0, 7).astype(np.int32)
            a = vector.step(cmd)
        state["a"] = a

    run()  # warm-up
    with_numpy = median_rate(run, n * steps, repetitions)
    cmd = np.full((n, 2), 5, np.int32)

    def run_fixed():
        for _ in range(steps):
            vector.step(cmd)

    alone = median_rate(run_fixed, n * steps, repetitions)
    return with_numpy, alone


def bench_single(config, steps, repetitions):
    backend = evoball.Backend(config)
    backend.reset(seed=1)

    def run():
        for i in range(steps):
            o = backend.step(5, 5 + (i & 1))
            if o.terminated or o.truncated:
                backend.reset(seed=i)

    run()
    python_rate = median_rate(run, steps, repetitions)
    n = 1024
    vector = evoball.VectorBackend(config, n)
    vector.reset(seeds=1)
    cmd = np.full((n, 2), 5, np.int32)
    cmd[:, 1] = 6
    calls = max(1, steps // n)

    def run_vector():
        for _ in range(calls):
            vector.step(cmd)

    run_vector()
    cpp_rate = median_rate(run_vector, n * calls, repetitions)
    return 1e6 / python_rate, 1e6 / cpp_rate


def bench_camera(frames, repetitions):
    try:
        camera = evoball.Camera()
    except evoball.RenderUnavailable as e:
        return None, str(e)
    rng = np.random.default_rng(2)
    poses = np.column_stack([rng.uniform(0.1, 0.7, frames), rng.uniform(0.1, 0.6, frames),
                             rng.uniform(-np.pi, np.pi, frames)])
    balls = np.tile([0.4, 0.35], (frames, 1))
    camera.render_batch(poses[:10], balls[:10])  # warm-up
    still = median_rate(lambda: camera.render_batch(poses, balls), frames, repetitions)
    k = max(1, frames // 10)
    spin = median_rate(lambda: camera.render_batch(poses[:k], balls[:k], spin_dps=360), k,
                       repetitions)
    return (still, spin), camera.gl


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", default="configs/ball_homing.yaml")
    p.add_argument("--repetitions", type=int, default=5)
    p.add_argument("--steps", type=int, default=2000, help="vector steps per repetition")
    p.add_argument("--frames", type=int, default=2000)
    p.add_argument("--cpu", action="store_true", help="per CPU second instead of wall time")
    args = p.parse_args()
    global CPU
    CPU = args.cpu
    print(f"medians of {args.repetitions} repetitions, per {'CPU' if CPU else 'wall'} second")
    config = evoball.load_config(args.config)
    with_numpy, alone = bench_vector(config, 64, args.steps, args.repetitions)
    print(f"VectorBackend lut, 64 slots, numpy linear controller: {with_numpy / 1e6:.3f} M "
          f"env-steps/s ({1e6 / with_numpy:.3f} us per env-step); fixed commands, no numpy: "
          f"{alone / 1e6:.3f} M env-steps/s")
    py_us, cpp_us = bench_single(config, 20 * args.steps, args.repetitions)
    print(f"Backend.step from Python: {py_us:.3f} us per call; the C++ step (VectorBackend of "
          f"1024, per slot): {cpp_us:.3f} us; overhead {py_us - cpp_us:.3f} us")
    rates, gl = bench_camera(args.frames, args.repetitions)
    if rates is None:
        print(f"Camera: not measured ({gl})")
    else:
        print(f"Camera.render_batch ({gl}): {rates[0]:.0f} frames/s still "
              f"({1e6 / rates[0]:.1f} us per frame), {rates[1]:.0f} frames/s spinning 360 deg/s "
              f"({1e6 / rates[1]:.1f} us per frame)")


if __name__ == "__main__":
    main()
