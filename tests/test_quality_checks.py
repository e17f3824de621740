"""Thresholds: pass, fail and skip; the assessment of a motion file with and without its human."""

from __future__ import annotations

import numpy as np

from harmon.io.motion_file import save_robot_motion
from harmon.quality import THRESHOLDS, assess, assess_saved
from harmon.quality.checks import run_checks
from harmon.robots.saved import open_motion
from tests.quality_motions import shifted, standing


def test_each_threshold_passes_fails_or_is_skipped():
    metrics = {
        "feet": {"sliding_share": 0.01, "penetration_max_cm": 2.5},
        "tracking": None,
        "balance": {"com_inside_share": 0.5},
    }
    by_name = {c.threshold.metric: c for c in run_checks(metrics)}
    assert by_name["feet.sliding_share"].passed is True
    assert by_name["feet.penetration_max_cm"].passed is False
    assert by_name["balance.com_inside_share"].passed is False  # ">=" threshold
    assert by_name["tracking.keypoint_mean_cm"].passed is None and by_name["tracking.keypoint_mean_cm"].value is None
    assert len(by_name) == len(THRESHOLDS)


def test_a_standing_motion_passes_every_check(robot):
    result, human = standing()
    quality = assess(result.motion, human, robot=robot, targets=result.targets)
    assert quality.passed, [c.as_dict() for c in quality.failed]
    assert quality.as_dict()["passed"] is True


def test_a_motion_file_is_assessed_with_the_human_beside_it_or_without(robot, tmp_path):
    result, human = standing()
    save_robot_motion(shifted(result.motion, velocity=(0.5, 0, 0)), tmp_path / "motion.npz")
    quality, found = assess_saved(open_motion(tmp_path), collisions=False)
    assert found is None and quality.metrics["tracking"] is None
    assert "feet.sliding_share" in {c.threshold.metric for c in quality.failed}
    np.save(tmp_path / "human_motion.npy", human.joints.astype(np.float32))
    quality, found = assess_saved(open_motion(tmp_path / "motion.npz"), collisions=False)
    assert found is not None and quality.metrics["tracking"]["keypoint_mean_cm"] > 10  # the robot drifted away
