"""load_config, Config printing, InputError and the exception translation."""

import pathlib

import pytest
import yaml

import evoball


def test_version_and_input_error_type():
    assert evoball.__version__.count(".") == 2
    assert issubclass(evoball.InputError, ValueError)
    assert issubclass(evoball.RenderUnavailable, RuntimeError)


def test_config_prints_as_yaml_with_overrides_applied():
    config = evoball.load_config("configs/ball_homing.yaml",
                                 {"trials.steps": 50, "backend": "bullet", "seed": 9})
    data = yaml.safe_load(str(config))
    assert data["task"] == "ball_homing"
    assert data["trials"]["steps"] == 50
    assert data["backend"] == "bullet"
    assert data["seed"] == 9
    assert config.path == "configs/ball_homing.yaml"
    assert config.overrides == ["trials.steps=50", "backend=bullet", "seed=9"]
    assert str(config) == config.yaml


def test_unknown_key_names_file_line_and_key(tmp_path):
    path = tmp_path / "bad.yaml"
    text = pathlib.Path("configs/ball_homing.yaml").read_text()
    text = text.replace("  tau_m: 0.066", "  tau_mm: 0.066")
    path.write_text(text)
    with pytest.raises(evoball.InputError) as e:
        evoball.load_config(str(path))
    assert e.value.file == str(path)
    assert e.value.key == "fitness.tau_mm"
    line = next(i for i, l in enumerate(text.splitlines(), 1) if "tau_mm" in l)
    assert e.value.line == line
    assert "tau_mm" in str(e.value)
    assert isinstance(e.value, ValueError)


def test_bad_override_value_and_missing_file():
    with pytest.raises(evoball.InputError) as e:
        evoball.load_config("configs/ball_homing.yaml", {"trials.steps": -3})
    assert e.value.key == "trials.steps"
    with pytest.raises(evoball.InputError) as e:
        evoball.load_config("configs/no_such_config.yaml")
    assert "no_such_config" in str(e.value)
    with pytest.raises(evoball.InputError):
        evoball.load_config("configs/ball_homing.yaml", ["trials.steps=3"])


def test_trial_seed_is_the_evaluators():
    assert evoball.trial_seed(1, 0, 0, 0) != evoball.trial_seed(1, 0, 0, 1)
    assert evoball.trial_seed(5, 0, 0, 3) == evoball.trial_seed(5, 0, 0, 3)


def test_non_robot_config_loads_but_has_no_backend():
    config = evoball.load_config("configs/bench/multiplexer6.yaml")
    assert yaml.safe_load(str(config))["task"] == "multiplexer6"
    with pytest.raises(evoball.InputError) as e:
        evoball.Backend(config)
    assert e.value.key == "task"
