"""evoball: evolutionary robotics with a Khepera, a ball and a line camera (docs/python.md).

The compiled core (evoball._core) binds the C++ layers: configs, the lut and bullet backends
(one, or many stepped together), the rendered line camera, controllers, experiments and the GP
engine. evoball.env adds Gymnasium-style environments in pure Python.
"""

import sys as _sys

from ._core import (  # noqa: F401
    Backend,
    Camera,
    Config,
    Controller,
    Experiment,
    InputError,
    Observation,
    RenderUnavailable,
    TrialStart,
    VectorBackend,
    __version__,
    gp,
    load_config,
    trial_seed,
)

_sys.modules[__name__ + ".gp"] = gp  # `import evoball.gp` and `from evoball.gp import ...`

from .env import BallEnv, VectorBallEnv  # noqa: E402,F401

__all__ = [
    "Backend", "BallEnv", "Camera", "Config", "Controller", "Experiment", "InputError",
    "Observation", "RenderUnavailable", "TrialStart", "VectorBackend", "VectorBallEnv",
    "__version__", "gp", "load_config", "trial_seed",
]
