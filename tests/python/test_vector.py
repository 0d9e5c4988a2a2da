"""VectorBackend: shapes and dtypes, per-slot equality with Backend, auto-reset, threads, errors."""

import numpy as np
import pytest

import evoball

HOMING = "configs/ball_homing.yaml"


def policy(ir, step):
    """A fixed, observation-dependent test policy: (n, 2) int levels."""
    turn = (ir[:, :3].sum(axis=1) > ir[:, 3:6].sum(axis=1)).astype(np.int64)
    left = np.where(turn == 1, 7, 2 + step % 6)
    right = np.where(turn == 1, 1, 6)
    return np.stack([left, right], axis=1)


def test_shapes_dtypes_and_read_only_views():
    v = evoball.VectorBackend(evoball.load_config(HOMING), 5)
    a = v.reset(seeds=[1, 2, 3, 4, 5])
    expect = {"ir": ((5, 8), np.float32), "sensors": ((5, 3), np.float32),
              "robot": ((5, 3), np.float64), "ball": ((5, 2), np.float64),
              "reward": ((5,), np.float64), "fitness": ((5,), np.float64),
              "terminated": ((5,), np.bool_), "truncated": ((5,), np.bool_),
              "contacts": ((5, 4), np.bool_), "steps": ((5,), np.int32),
              "episode": ((5,), np.int64)}
    for key, (shape, dtype) in expect.items():
        assert a[key].shape == shape, key
        assert a[key].dtype == dtype, key
        assert not a[key].flags.writeable, key
    starts = v.starts
    for i in range(5):
        assert tuple(a["robot"][i]) == pytest.approx(starts[i % len(starts)].robot)
    b = v.step(np.full((5, 2), 5, dtype=np.int32))
    assert np.all(b["steps"] == 1)


def test_each_slot_is_the_backend_with_its_seed_and_start():
    config = evoball.load_config(HOMING, {"trials.steps": 40})
    n = 6
    seeds = [100 + 7 * i for i in range(n)]
    starts = [(3 * i) % 8 for i in range(n)]
    v = evoball.VectorBackend(config, n)
    a = v.reset(seeds=seeds, starts=starts)
    singles = [evoball.Backend(config) for _ in range(n)]
    obs = [b.reset(start=s, seed=seed) for b, s, seed in zip(singles, starts, seeds)]
    for t in range(35):
        ir = a["ir"].copy()
        live = [not (o.terminated or o.truncated) for o in obs]
        for i in range(n):
            if live[i] or a["episode"][i] == 0:
                assert np.array_equal(ir[i], obs[i].ir), (t, i)
        commands = policy(ir, t)
        a = v.step(commands)
        for i in range(n):
            if not live[i]:
                continue  # VectorBackend resets this slot now; covered by the auto-reset test
            obs[i] = singles[i].step(int(commands[i, 0]), int(commands[i, 1]))
            assert a["robot"][i] == pytest.approx(obs[i].robot, abs=0)
            assert a["reward"][i] == obs[i].reward
            assert a["terminated"][i] == obs[i].terminated
            assert a["truncated"][i] == obs[i].truncated


def test_auto_reset_next_step_with_derived_seeds():
    config = evoball.load_config(HOMING, {"trials.steps": 5})
    v = evoball.VectorBackend(config, 3)
    v.reset(seeds=[1, 2, 3])
    c = np.full((3, 2), 3)  # stand still: every slot is truncated at T = 5
    for _ in range(4):
        a = v.step(c)
        assert not a["truncated"].any()
    a = v.step(c)
    assert a["truncated"].all() and not a["terminated"].any()
    assert np.all(a["steps"] == 5)
    a = v.step(c)  # the next step resets
    assert np.all(a["steps"] == 0) and np.all(a["episode"] == 1)
    assert np.all(a["reward"] == 0) and not a["truncated"].any()
    # episode 1 of a slot is a fresh trial of the same start with its own seed
    for i in range(3):
        assert tuple(a["robot"][i]) == pytest.approx(v.starts[i].robot)


def test_threads_do_not_change_results():
    config = evoball.load_config(HOMING, {"trials.steps": 30})
    runs = []
    for threads in (1, 2):
        v = evoball.VectorBackend(config, 16, threads=threads)
        a = v.reset(seeds=7)
        trace = []
        for t in range(45):
            a = v.step(policy(a["ir"], t))
            trace.append((a["robot"].copy(), a["reward"].copy(), a["episode"].copy()))
        runs.append(trace)
    for (r1, w1, e1), (r2, w2, e2) in zip(*runs):
        assert np.array_equal(r1, r2) and np.array_equal(w1, w2) and np.array_equal(e1, e2)


def test_bad_commands_and_arguments():
    v = evoball.VectorBackend(evoball.load_config(HOMING), 4)
    v.reset()
    with pytest.raises(evoball.InputError, match="shape"):
        v.step(np.zeros((3, 2), dtype=np.int32))
    with pytest.raises(evoball.InputError, match="integer"):
        v.step(np.zeros((4, 2), dtype=np.float64))
    bad = np.zeros((4, 2), dtype=np.int64)
    bad[2, 1] = 8
    with pytest.raises(evoball.InputError, match="slot 2"):
        v.step(bad)
    with pytest.raises(evoball.InputError):
        v.reset(seeds=[1, 2])
    with pytest.raises(evoball.InputError):
        v.reset(starts=[0, 1, 2, 99])
    with pytest.raises(evoball.InputError):
        evoball.VectorBackend(evoball.load_config(HOMING), 0)
