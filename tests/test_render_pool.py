"""Frames drawn by the pool of render threads equal those of one renderer, in order."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.render.outputs import render_motion
from harmon.render.pool import RenderPool, default_workers
from harmon.render.scene import MotionRenderer

SIZE = 64


def _raise(robot, frames=12):
    q = np.zeros((frames, len(robot.joint_names)))
    q[:, robot.index("right_shoulder_pitch_joint")] = np.linspace(0.0, -2.0, frames)
    root = np.tile([0.0, 0.0, 0.923], (frames, 1))
    return robot.make_motion(30.0, q, root, np.tile([1.0, 0, 0, 0], (frames, 1)))


def test_two_threads_draw_the_same_frames_as_one_renderer_in_order(robot):
    motion = _raise(robot)
    with MotionRenderer(robot, size=SIZE) as single:
        track = single.camera_track(motion)
        expected = [single.render_frame(motion, k, track=track) for k in range(motion.num_frames)]
    with RenderPool(robot, SIZE, workers=2) as pool:
        jobs = [lambda r, k=k: r.render_frame(motion, k, track=track) for k in range(motion.num_frames)]
        got = list(pool.map(jobs, window=3))
        assert len({pool.submit(lambda r: id(r), worker=w).result() for w in range(2)}) == 2
    assert all(np.array_equal(a, b) for a, b in zip(expected, got, strict=True))


def test_an_error_in_a_worker_reaches_the_caller_and_the_pool_goes_on(robot):
    with RenderPool(robot, SIZE, workers=2) as pool:
        with pytest.raises(ZeroDivisionError):
            pool.call(lambda r: 1 / 0)
        assert pool.call(lambda r: r.size) == SIZE


def test_render_threads_follow_the_environment(monkeypatch):
    monkeypatch.setenv("HARMON_RENDER_THREADS", "3")
    assert default_workers() == 3
    monkeypatch.delenv("HARMON_RENDER_THREADS")
    assert 1 <= default_workers() <= 4


def test_render_motion_through_the_pool_matches_one_renderer(robot, tmp_path):
    motion = _raise(robot)
    pooled = render_motion(motion, tmp_path / "pool", robot=robot, size=SIZE, frames=2, workers=2)
    alone = render_motion(motion, tmp_path / "one", robot=robot, size=SIZE, frames=2, workers=1)
    assert pooled.frame_indices == alone.frame_indices
    for a, b in zip(pooled.frames, alone.frames, strict=True):
        assert a.read_bytes() == b.read_bytes()
