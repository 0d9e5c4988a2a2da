"""Gymnasium-style environments over evoball.Backend and evoball.VectorBackend, in pure Python.

They follow the Gymnasium API (reset(seed=None, options=None) -> (obs, info); step(action) ->
(obs, reward, terminated, truncated, info); observation_space and action_space) without needing
gymnasium: when it is importable, BallEnv subclasses gymnasium.Env and uses gymnasium.spaces,
else the stand-ins of evoball.spaces. The task (reward, termination) is the config's: the
reward of a step is the fitness gained in it, so an episode's rewards sum to the trial's fitness.

Observation: float32 vector of 11 in [0, 1]: ir0..ir7, ball detector, goal detector, ball
position. Action: MultiDiscrete([8, 8]): the (left, right) wheel speed-level indices.
"""

import numpy as np

from . import _core

try:  # pragma: no cover - depends on the machine
    import gymnasium as _gym
    from gymnasium import spaces as _spaces

    _Base = _gym.Env
except ImportError:  # Debian 12 has no gymnasium package
    from . import spaces as _spaces

    _Base = object

#: Length of the observation vector.
OBS_SIZE = 11
#: Wheel speed levels per wheel.
LEVELS = 8


def _input_error(key, message):
    """An evoball.InputError without a file (an argument), like the compiled core raises."""
    error = _core.InputError(f"{key}: {message}")
    error.file, error.line, error.key, error.message = "", 0, key, message
    return error


def _load(config, overrides=None):
    if isinstance(config, _core.Config):
        return config
    return _core.load_config(str(config), overrides or {})


class BallEnv(_Base):
    """One robot-task trial per episode on a Backend (lut or bullet).

    reset(seed) draws the episode's start (one of the config's trials.starts) and trial seed from
    the environment's generator, seeded by seed (numpy's default_rng)."""

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, config, backend="", overrides=None):
        self._backend = _core.Backend(_load(config, overrides), backend)
        self.observation_space = _spaces.Box(0.0, 1.0, shape=(OBS_SIZE,), dtype=np.float32)
        self.action_space = _spaces.MultiDiscrete([LEVELS, LEVELS])
        self._np_random = np.random.default_rng()
        self.max_steps = self._backend.max_steps  #: T, control steps of an episode

    @property
    def np_random(self):
        """The environment's generator (numpy Generator)."""
        return self._np_random

    @property
    def backend(self):
        """The underlying evoball.Backend."""
        return self._backend

    @staticmethod
    def _vector(o):
        v = np.empty(OBS_SIZE, dtype=np.float32)
        v[:8] = o.ir
        v[8] = o.ball_detector
        v[9] = o.goal_detector
        v[10] = o.ball_position
        return v

    @staticmethod
    def _info(o, **extra):
        info = {"robot": o.robot, "ball": o.ball, "fitness": o.fitness,
                "termination": o.termination, "step": o.step}
        info.update(extra)
        return info

    def reset(self, *, seed=None, options=None):
        """Starts an episode; options may fix {'start': index, 'trial_seed': int}."""
        if seed is not None:
            self._np_random = np.random.default_rng(seed)
        options = options or {}
        starts = len(self._backend.starts)
        start = int(options.get("start", self._np_random.integers(starts)))
        trial_seed = int(options.get("trial_seed", self._np_random.integers(2**63)))
        o = self._backend.reset(start, trial_seed)
        return self._vector(o), self._info(o, start=start, trial_seed=trial_seed)

    def step(self, action):
        """One control step with action = (left, right) level indices 0..7."""
        a = np.asarray(action)
        if a.shape != (2,) or a.dtype.kind not in "iu":
            raise _input_error("action", f"must be 2 integer levels 0..7, got {action!r}")
        o = self._backend.step(int(a[0]), int(a[1]))
        return (self._vector(o), float(o.reward), bool(o.terminated), bool(o.truncated),
                self._info(o))

    def render(self):
        """No rendering (use evoball.Camera for camera frames)."""
        return None

    def close(self):
        """Nothing to release."""


class VectorBallEnv:
    """num_envs episodes stepped together in C++ (VectorBackend), Gymnasium vector-env style with
    next-step auto-reset: a slot that ended in one step is reset by the next (its action ignored,
    reward 0). Observations (num_envs, 11) float32; actions (num_envs, 2) integers."""

    metadata = {"render_modes": [], "autoreset_mode": "next_step"}

    def __init__(self, config, num_envs, backend="", threads=1, overrides=None):
        self._vector = _core.VectorBackend(_load(config, overrides), num_envs, backend, threads)
        self.num_envs = num_envs
        self.single_observation_space = _spaces.Box(0.0, 1.0, shape=(OBS_SIZE,), dtype=np.float32)
        self.single_action_space = _spaces.MultiDiscrete([LEVELS, LEVELS])
        self.observation_space = _spaces.Box(0.0, 1.0, shape=(num_envs, OBS_SIZE),
                                             dtype=np.float32)
        self.action_space = _spaces.MultiDiscrete(np.full((num_envs, 2), LEVELS))
        self.max_steps = self._vector.max_steps  #: T, control steps of an episode

    @property
    def backend(self):
        """The underlying evoball.VectorBackend."""
        return self._vector

    @staticmethod
    def _obs(arrays):
        return np.concatenate([arrays["ir"], arrays["sensors"]], axis=1)

    @staticmethod
    def _info(arrays):
        return {"robot": arrays["robot"].copy(), "ball": arrays["ball"].copy(),
                "fitness": arrays["fitness"].copy(), "episode": arrays["episode"].copy()}

    def reset(self, *, seed=None, options=None):
        """Resets every slot: slot i gets trial_seed(seed, 0, 0, i) (seed None: the config's) and
        start i mod len(starts), or options {'seeds': [...], 'starts': [...]}."""
        options = options or {}
        arrays = self._vector.reset(options.get("seeds", seed), options.get("starts"))
        return self._obs(arrays), self._info(arrays)

    def step(self, actions):
        """One step of every slot; actions (num_envs, 2) integer levels 0..7."""
        arrays = self._vector.step(np.asarray(actions))
        return (self._obs(arrays), arrays["reward"].copy(), arrays["terminated"].copy(),
                arrays["truncated"].copy(), self._info(arrays))

    def close(self):
        """Nothing to release."""
