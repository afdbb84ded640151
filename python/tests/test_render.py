"""rgb_array rendering: shape, dtype, size option and non-blank content."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest


def distinct_colours(frame):
    return len(np.unique(frame.reshape(-1, 3), axis=0))


def test_rgb_array_frames_show_a_scene(task_id):
    env = gymnasium.make(task_id, render_mode="rgb_array")
    env.reset(seed=0)
    for _ in range(10):
        env.step(np.array([0.8, 0.1]))
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert frame.shape[:2] == (400, 400)
    # World, robot, trail and hits are drawn in several colours over a background.
    assert distinct_colours(frame) >= 4
    assert frame.std() > 5.0
    background = np.all(frame == frame[0, 0], axis=2).mean()
    assert background < 0.98, "almost the whole image is one colour"
    again = env.render()
    assert again is not frame and np.array_equal(again, frame)


def test_render_size_is_width_by_height():
    env = gymnasium.make(
        "swarmslam/LandmarkField-v0", render_mode="rgb_array", render_size=(320, 200)
    )
    env.reset(seed=0)
    assert env.render().shape == (200, 320, 3)


def test_vector_render_returns_one_frame_per_sub_env():
    envs = gymnasium.make_vec(
        "swarmslam/TransformerTank-v0",
        num_envs=2,
        vectorization_mode="vector_entry_point",
        render_mode="rgb_array",
        render_size=(64, 48),
    )
    envs.reset(seed=1)
    frames = envs.render()
    assert len(frames) == 2 and all(f.shape == (48, 64, 3) for f in frames)


def test_render_without_mode_warns_and_returns_none():
    env = gymnasium.make("swarmslam/LandmarkField-v0").unwrapped
    env.reset(seed=0)
    with pytest.warns(UserWarning, match="render mode"):
        assert env.render() is None
