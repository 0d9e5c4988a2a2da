"""Backend: observations, dtypes, errors, determinism, and the same trajectory as `evoball eval`."""

import math

import numpy as np
import pytest

import evoball
from conftest import read_csv, run_cli

PUSHING = "configs/ball_pushing.yaml"
PRIMITIVE = "configs/primitives/pushing_s4.txt"


def test_reset_and_step_give_typed_observations():
    backend = evoball.Backend(evoball.load_config("configs/ball_homing.yaml"))
    assert backend.name == "lut"
    assert backend.module == "homing"
    assert backend.max_steps == 200
    assert len(backend.speed_levels_mps) == 8
    assert backend.control_step_s == pytest.approx(0.2)
    o = backend.reset(start=1, seed=7)
    assert o.step == 0
    assert o.ir.dtype == np.float32 and o.ir.shape == (8,)
    assert np.all((o.ir >= 0) & (o.ir <= 1))
    x, y, theta = o.robot
    assert (x, y) == pytest.approx((0.68, 0.12))
    assert theta == pytest.approx(math.pi / 2)
    assert o.ball == pytest.approx((0.4, 0.35))
    assert o.termination == "none"
    assert set(o.contacts) == {"robot_wall", "robot_ball", "ball_wall", "ball_in_goal"}
    o2 = backend.step(7, 7)
    assert o2.step == 1
    assert o2.command == (7, 7)
    assert o2.robot[1] > y  # heading +y at full speed
    assert isinstance(o2.reward, float) and isinstance(o2.terminated, bool)


def test_same_seed_same_observations_and_the_seed_matters():
    backend = evoball.Backend(evoball.load_config("configs/ball_homing.yaml"))

    def run(seed):
        backend.reset(start=0, seed=seed)
        return [backend.step(6, 5).ir for _ in range(30)]

    a, b, c = run(3), run(3), run(4)
    assert all(np.array_equal(p, q) for p, q in zip(a, b))
    assert not all(np.array_equal(p, q) for p, q in zip(a, c))  # IR noise comes from the seed


def test_bad_arguments_raise_input_error():
    backend = evoball.Backend(evoball.load_config("configs/ball_homing.yaml"))
    with pytest.raises(evoball.InputError) as e:
        backend.step(8, 0)
    assert e.value.key == "left_level"
    with pytest.raises(evoball.InputError):
        backend.step(0, -1)
    with pytest.raises(evoball.InputError) as e:
        backend.reset(start=99)
    assert e.value.key == "start"
    with pytest.raises(evoball.InputError):  # off the pitch: Backend::Reset's InputError
        backend.reset(start=evoball.TrialStart((5.0, 5.0, 0.0), (0.4, 0.35)))
    with pytest.raises(evoball.InputError):
        evoball.Backend(evoball.load_config("configs/ball_homing.yaml"), backend="ode")
    backend.reset(start=evoball.TrialStart((0.2, 0.2, 0.0), None))
    assert not backend.observation.has_ball


def python_trajectory(backend_name, seed, trials):
    """Runs the primitive on every trial as RobotExperiment::EvaluateRecorded does."""
    config = evoball.load_config(PUSHING, {"trials.steps": 60})
    backend = evoball.Backend(config, backend_name)
    controller = evoball.Controller.from_file(PRIMITIVE)
    rows = []
    for trial in range(trials):
        controller.reset()
        o = backend.reset(start=trial, seed=evoball.trial_seed(seed, 0, 0, trial))
        while True:
            left, right = controller.act(o)
            rows.append((trial, o.step, *o.robot, *o.ball, *o.ir, left, right, o.fitness))
            if o.terminated or o.truncated or o.step >= backend.max_steps:
                break
            o = backend.step(left, right)
    return rows


@pytest.mark.parametrize("backend_name", ["lut", "bullet"])
def test_same_trajectory_as_evoball_eval(evoball_bin, tmp_path, backend_name):
    seed = 11
    run_cli(evoball_bin, "eval", PRIMITIVE, "--config", PUSHING, "--backend", backend_name,
            "--seed", str(seed), "--set", "trials.steps=60", "--out", str(tmp_path))
    cli = read_csv(tmp_path / "trajectory.csv")
    ours = python_trajectory(backend_name, seed, trials=6)
    assert len(ours) == len(cli)
    for mine, theirs in zip(ours, cli):
        trial, step, rx, ry, rt, bx, by = mine[:7]
        assert trial == int(theirs["trial"]) and step == int(theirs["step"])
        assert f"{rx:.6f}" == theirs["robot_x_m"] and f"{ry:.6f}" == theirs["robot_y_m"]
        assert f"{rt:.6f}" == theirs["robot_theta_rad"]
        assert f"{bx:.6f}" == theirs["ball_x_m"] and f"{by:.6f}" == theirs["ball_y_m"]
        ir = mine[7:15]
        assert [f"{v:.5f}" for v in ir] == [theirs[f"ir{i}"] for i in range(8)] or \
            np.allclose(ir, [float(theirs[f"ir{i}"]) for i in range(8)], atol=1e-5)
        assert (mine[15], mine[16]) == (int(theirs["left_level"]), int(theirs["right_level"]))
        assert f"{mine[17]:.6f}" == theirs["fitness"]
