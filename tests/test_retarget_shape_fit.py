"""Shape fitting: the human is resized to the robot before IK."""

from __future__ import annotations

import numpy as np

from harmon.retarget.robot_keypoints import t_pose_keypoints
from harmon.retarget.shape_fit import fit_segments, fit_smpl_shape
from harmon.skeleton import INDEX
from harmon.types import HumanMotion


def _random_walker(seed: int = 0, scale: float = 1.2) -> HumanMotion:
    """A standing skeleton of another size with a little motion."""
    from harmon.robots import load_robot
    from tests.test_retarget_ik import _standing_human  # robot-proportioned base pose

    base = _standing_human(load_robot("gr1t1"), frames=20).joints * scale
    rng = np.random.default_rng(seed)
    joints = base + rng.normal(scale=0.005, size=base.shape)
    return HumanMotion(joints, fps=20)


def test_segment_fit_gives_the_robot_its_own_limb_lengths(robot):
    human = _random_walker()
    fit = fit_segments(human, robot)
    kp = t_pose_keypoints(robot)
    j = fit.human.joints
    for a, b in (("l_shoulder", "l_elbow"), ("r_elbow", "r_wrist"), ("l_hip", "l_knee"), ("r_knee", "r_ankle")):
        human_len = np.linalg.norm(j[:, INDEX[b]] - j[:, INDEX[a]], axis=-1)
        robot_len = np.linalg.norm(kp[b] - kp[a])
        assert np.all(np.abs(human_len - robot_len) < 0.005), (
            f"{a}-{b} off by {100 * np.abs(human_len - robot_len).max():.1f} cm"
        )


def test_segment_fit_scales_the_root_path_by_leg_length(robot):
    human = _random_walker(scale=1.25)
    fit = fit_segments(human, robot)
    assert abs(fit.scale - 1 / 1.25) < 0.03
    assert fit.summary()["residual_mean_cm"] < 10.0
    assert set(fit.residual_cm) == set(robot.spec.retarget_frames)


def test_smpl_shape_fit_recovers_the_shape_that_matches_the_robot(robot):
    kp = t_pose_keypoints(robot)
    rng = np.random.default_rng(1)
    shapedirs = rng.normal(scale=0.03, size=(24, 3, 10))
    true_beta = rng.normal(size=10)
    true_scale = 0.9
    robot_rest = np.zeros((24, 3))
    for name, pos in kp.items():
        robot_rest[INDEX[name]] = pos
    # a model whose T pose at true_beta and true_scale is exactly the robot's
    j0 = robot_rest / true_scale - shapedirs @ true_beta
    betas, scale, residual = fit_smpl_shape(j0, shapedirs, robot, regularisation=1e-8)
    assert abs(scale - true_scale) < 1e-3
    assert np.allclose(betas, true_beta, atol=1e-2)
    assert max(residual.values()) < 0.1  # cm
