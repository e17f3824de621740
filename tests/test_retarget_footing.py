"""Where the feet go: a swinging foot's heading between its plants, and a walk's hips at landing."""

from __future__ import annotations

import numpy as np

from harmon.geometry import matrix_heading, rot_z
from harmon.retarget.footing import swing_heading


def test_a_swinging_foot_turns_smoothly_from_the_plant_it_leaves_to_the_one_it_reaches():
    mask = np.zeros(50, dtype=bool)
    mask[:10] = mask[30:40] = True
    rng = np.random.default_rng(0)
    yaw = np.radians(rng.uniform(-180.0, 180.0, size=50))  # a steep human foot's heading: any direction
    yaw[:10], yaw[30:40] = 0.0, np.radians(40.0)
    heading = rot_z(yaw)
    swing_heading(heading, mask)
    turned = np.degrees(matrix_heading(heading))
    assert np.allclose(turned[:10], 0.0) and np.allclose(turned[30:], 40.0)  # plants kept, the last held after
    step = np.diff(turned[9:31])
    assert np.all(step >= 0.0)  # one way, from 0 to 40 deg
    assert step.max() < 4.0  # [deg] per frame: 40 deg over a 20-frame swing, at most ~1.9x the mean rate


def test_the_walks_hips_no_longer_jolt_where_a_foot_lands(shared_data, robot):
    """Before, the human's foot heading (its toes pointing down) swung the hip yaw 20-27 deg in one
    frame at 42 frames of these two walks."""
    from harmon.motion import load_motion
    from harmon.retarget import retarget

    hips = robot.indices(["left_hip_yaw_joint", "right_hip_yaw_joint"])
    jolts = 0
    for clip in ("walk", "walk-left"):
        path = sorted((shared_data / "bandai").glob(f"dataset-1_{clip}_normal_*.bvh"))[0]
        motion = retarget(load_motion(path), robot).motion
        q = robot.reorder(motion)[:, hips]  # (T, 2) [rad]
        change = np.abs(np.diff(q, n=2, axis=0)) * motion.fps / robot.velocity[hips]  # over the speed limit
        jolts += int(np.any(change > 0.5, axis=1).sum())
        assert np.degrees(np.abs(np.diff(q, axis=0)).max()) < 18.0  # [deg] per frame
    assert jolts <= 10
