"""The human figure: read from human_motion.npy, placed beside the robot, sampled in time."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import InputError
from harmon.render.camera import view_azimuth
from harmon.render.human import BONES, human_joints_at, human_offset, load_human_joints
from harmon.types import HumanMotion


def test_front_view_puts_the_figure_one_metre_to_the_robots_right():
    assert human_offset(view_azimuth("front", 0.0)) == pytest.approx([0.0, -1.0, 0.0])
    yaw = np.radians(90.0)  # robot facing +y: its right is +x
    assert human_offset(view_azimuth("front", yaw)) == pytest.approx([1.0, 0.0, 0.0], abs=1e-12)


def test_side_view_puts_the_figure_in_front_of_the_robot():
    assert human_offset(view_azimuth("side", 0.0)) == pytest.approx([1.0, 0.0, 0.0], abs=1e-12)


def test_figure_is_sampled_by_time_and_held_past_the_end():
    joints = np.zeros((3, 22, 3))
    joints[:, 0, 0] = [0.0, 1.0, 2.0]
    human = HumanMotion(joints=joints, fps=10.0)
    assert human_joints_at(human, 0.05)[0, 0] == pytest.approx(0.5)
    assert human_joints_at(human, 5.0)[0, 0] == pytest.approx(2.0)


def test_every_joint_but_the_pelvis_hangs_from_one_bone():
    assert len(BONES) == 21 and {c for _, c in BONES} == set(range(1, 22))


def test_human_motion_file_is_read_with_the_motion_rate(tmp_path):
    path = tmp_path / "human_motion.npy"
    np.save(path, np.zeros((4, 22, 3)))
    human = load_human_joints(path, fps=30.0)
    assert human.num_frames == 4 and human.fps == 30.0


@pytest.mark.parametrize("shape", [(4, 21, 3), (22, 3)])
def test_wrong_shape_is_an_input_error(tmp_path, shape):
    path = tmp_path / "bad.npy"
    np.save(path, np.zeros(shape))
    with pytest.raises(InputError, match="22, 3"):
        load_human_joints(path, fps=30.0)


def test_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(InputError, match="no such"):
        load_human_joints(tmp_path / "none.npy", fps=30.0)
