"""BallEnv and VectorBallEnv against a hand-written Gymnasium API checker (and gymnasium's own
checker where gymnasium is installed)."""

import numpy as np
import pytest

import evoball
from evoball.env import BallEnv, VectorBallEnv

HOMING = "configs/ball_homing.yaml"


def check_space(space, x):
    assert space.contains(x), (space, x)
    s = space.sample()
    assert space.contains(s)


def check_env(env, steps=300):
    """What gymnasium.utils.env_checker checks that applies without gymnasium: the spaces, the
    reset and step signatures and types, seeding determinism, episodes that end."""
    assert env.observation_space.shape == (11,) and env.observation_space.dtype == np.float32
    assert list(env.action_space.nvec) == [8, 8]
    obs, info = env.reset(seed=42)
    assert isinstance(info, dict)
    assert obs.dtype == np.float32
    check_space(env.observation_space, obs)
    obs2, info2 = env.reset(seed=42)
    assert np.array_equal(obs, obs2) and info["start"] == info2["start"]
    assert info["trial_seed"] == info2["trial_seed"]
    # the same seed and actions: the same episode; rewards sum to the trial's fitness
    traces = []
    for _ in range(2):
        obs, info = env.reset(seed=7)
        env.action_space.seed(3)
        trace, total, ended = [], 0.0, False
        for t in range(steps):
            action = env.action_space.sample()
            result = env.step(action)
            assert isinstance(result, tuple) and len(result) == 5
            obs, reward, terminated, truncated, info = result
            check_space(env.observation_space, obs)
            assert isinstance(reward, float)
            assert isinstance(terminated, bool) and isinstance(truncated, bool)
            assert isinstance(info, dict)
            total += reward
            trace.append((obs.copy(), reward))
            if terminated or truncated:
                ended = True
                assert t + 1 <= env.max_steps
                assert total == pytest.approx(info["fitness"])
                break
        assert ended, "an episode must end within max_steps"
        traces.append(trace)
    assert len(traces[0]) == len(traces[1])
    assert all(np.array_equal(a[0], b[0]) and a[1] == b[1] for a, b in zip(*traces))
    with pytest.raises(ValueError):
        env.step(np.array([8, 0]))
    with pytest.raises(evoball.InputError) as e:
        env.step(np.array([0.5, 1.0]))
    assert e.value.key == "action"
    env.close()


@pytest.mark.parametrize("backend", ["lut", "bullet"])
def test_ball_env_passes_the_checker(backend):
    check_env(BallEnv(evoball.load_config(HOMING, {"trials.steps": 60}), backend))


def test_ball_env_takes_a_path_and_fixed_options():
    env = BallEnv(HOMING, overrides={"trials.steps": 20})
    obs, info = env.reset(options={"start": 3, "trial_seed": 99})
    assert info["start"] == 3 and info["trial_seed"] == 99
    backend = evoball.Backend(evoball.load_config(HOMING, {"trials.steps": 20}))
    o = backend.reset(start=3, seed=99)
    assert np.array_equal(obs[:8], o.ir)


def test_vector_env_api():
    env = VectorBallEnv(HOMING, 8, overrides={"trials.steps": 10})
    assert env.single_observation_space.shape == (11,)
    assert env.observation_space.shape == (8, 11)
    obs, info = env.reset(seed=5)
    assert obs.shape == (8, 11) and obs.dtype == np.float32
    assert env.observation_space.contains(obs)
    actions = env.action_space.sample()
    assert actions.shape == (8, 2)
    ends = 0
    for _ in range(11):
        obs, reward, terminated, truncated, info = env.step(actions)
        assert reward.shape == (8,) and terminated.dtype == np.bool_
        assert env.observation_space.contains(obs)
        ends += int(np.sum(terminated | truncated))
    assert ends >= 8  # every slot ended once within T = 10 steps
    assert np.all(info["episode"] >= 1)  # and was auto-reset on the following step


def test_gymnasium_checker_where_installed():
    gymnasium = pytest.importorskip("gymnasium")
    from gymnasium.utils.env_checker import check_env as gym_check

    env = BallEnv(HOMING, overrides={"trials.steps": 30})
    assert isinstance(env, gymnasium.Env)
    gym_check(env, skip_render_check=True)
