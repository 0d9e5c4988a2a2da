"""Camera: uint8 frames equal to `evoball render`, batches equal to single frames, errors."""

import numpy as np
import pytest

import evoball
from conftest import run_cli


@pytest.fixture(scope="module")
def camera():
    try:
        return evoball.Camera()
    except evoball.RenderUnavailable as e:
        pytest.skip(f"no off-screen GL here: {e}")


def test_frame_is_uint8_pixels(camera):
    f = camera.render((0.2, 0.35, 0.0), (0.4, 0.35))
    assert f.dtype == np.uint8 and f.shape == (camera.pixels,) == (64,)
    empty = camera.render((0.2, 0.35, 0.0), None)
    assert not np.array_equal(f, empty)  # the ball is in view


def test_same_frame_as_evoball_render(camera, evoball_bin, tmp_path):
    # evoball render --seed S seeds both the noise and the camera's non-uniformity; the default
    # camera's non-uniformity seed is 213
    png = tmp_path / "strip.png"
    out = run_cli(evoball_bin, "render", "--pose", "0.2,0.35,10", "--ball", "0.4,0.35",
                  "--seed", "213", "--out", str(png))
    cli = np.array([int(v) for v in out.strip().splitlines()[-1].split()], dtype=np.uint8)
    ours = camera.render((0.2, 0.35, np.deg2rad(10)), (0.4, 0.35), seed=213)
    assert np.array_equal(ours, cli)
    out = run_cli(evoball_bin, "render", "--pose", "0.2,0.35,10", "--ball", "0.4,0.35",
                  "--seed", "213", "--spin-dps", "300", "--light", "0.5", "--out", str(png))
    cli = np.array([int(v) for v in out.strip().splitlines()[-1].split()], dtype=np.uint8)
    ours = camera.render((0.2, 0.35, np.deg2rad(10)), (0.4, 0.35), spin_dps=300, light=0.5,
                         seed=213)
    assert np.array_equal(ours, cli)


def test_batch_rows_are_single_frames(camera):
    poses = np.array([[0.2, 0.35, 0.0], [0.6, 0.2, 2.0], [0.3, 0.5, -1.0]])
    balls = np.array([[0.4, 0.35], [0.4, 0.35], [0.5, 0.3]])
    batch = camera.render_batch(poses, balls, spin_dps=90, seeds=[4, 5, 6])
    assert batch.dtype == np.uint8 and batch.shape == (3, 64)
    for i in range(3):
        assert np.array_equal(batch[i], camera.render(poses[i], balls[i], spin_dps=90,
                                                      seed=4 + i))
    assert np.array_equal(camera.render_batch(poses, None, seeds=1)[1],
                          camera.render(poses[1], None, seed=2))


def test_camera_errors(camera):
    with pytest.raises(evoball.InputError):
        camera.render((0.2, 0.35), None)
    with pytest.raises(evoball.InputError):
        camera.render((0.2, float("nan"), 0.0), None)
    with pytest.raises(evoball.InputError):
        camera.render((0.2, 0.35, 0.0), None, light=0.0)
    with pytest.raises(evoball.InputError):
        camera.render_batch(np.zeros((2, 2)))
    with pytest.raises(evoball.InputError):
        camera.render_batch(np.zeros((2, 3)), np.zeros((3, 2)))


def test_camera_from_a_config():
    config = evoball.load_config("configs/ball_homing.yaml", {"camera.output_pixels": 32})
    try:
        camera = evoball.Camera(config)
    except evoball.RenderUnavailable as e:
        pytest.skip(str(e))
    assert camera.pixels == 32
    assert camera.render((0.2, 0.35, 0.0), None).shape == (32,)
