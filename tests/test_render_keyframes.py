"""The sampled frames land where the action is: the deepest nod, the raised arm, not equal spacing."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import UnknownNameError
from harmon.render.keyframes import select_frames

FPS = 30.0


def _nod_and_wave(robot, frames=121):
    """A nod peaking at frames 48 and 72 (15°) while the right arm stays down until a raise at 100."""
    t = np.arange(frames)
    q = np.zeros((frames, len(robot.joint_names)))
    pitch = robot.spec.groups["head"][2]
    q[:, robot.index(pitch)] = np.radians(15.0) * (np.exp(-(((t - 48) / 6.0) ** 2)) + np.exp(-(((t - 72) / 6.0) ** 2)))
    q[:, robot.index("right_shoulder_pitch_joint")] = -1.5 * np.exp(-(((t - 100) / 8.0) ** 2))
    root = np.tile([0.0, 0.0, 0.923], (frames, 1))
    return robot.make_motion(FPS, q, root, np.tile([1.0, 0, 0, 0], (frames, 1)))


def test_equal_sampling_misses_the_nod(robot):
    keys = select_frames(_nod_and_wave(robot), 4, sampling="equal", robot=robot)
    assert keys.indices == (0, 40, 80, 120) and keys.source == "equal"


def test_without_a_plan_the_peaks_of_joint_motion_are_shown(robot):
    keys = select_frames(_nod_and_wave(robot), 4, robot=robot)
    assert keys.source == "joint-peaks"
    assert 100 in keys.indices  # the arm raise
    assert {48, 72} <= set(keys.indices)  # both nods, one frame each
    assert "peak of head motion" in keys.reasons[keys.indices.index(48)]


def test_with_a_plan_each_action_gets_its_moment(robot):
    plan = {
        "plan": {
            "actions": [{"kind": "raise", "side": "right", "start": 2.9, "end": 3.9}],
            "head": [{"kind": "nod", "start": 1.2, "end": 2.8}],
            "hands": [],
        }
    }
    keys = select_frames(_nod_and_wave(robot), 3, plan=plan, robot=robot)
    assert keys.source == "plan"
    assert keys.indices == (48, 72, 100) and keys.reasons == ("nod", "peak of head motion", "raise")
    keys = select_frames(_nod_and_wave(robot), 4, plan=plan, robot=robot)  # no peak left: equal spacing fills in
    assert "even spacing" in keys.reasons and {48, 72, 100} <= set(keys.indices)


def test_short_motions_and_bad_names(robot):
    short = _nod_and_wave(robot, frames=3)
    assert select_frames(short, 4, robot=robot).indices == (0, 1, 1, 2)
    with pytest.raises(UnknownNameError, match="sampling"):
        select_frames(short, 2, sampling="random", robot=robot)
