"""Where the feet go: a swinging foot's heading between its plants, and a walk's hips at landing."""

from __future__ import annotations

import numpy as np
import pytest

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


def test_a_sole_leaves_and_reaches_its_plant_from_rest_however_fast_the_human_foot_rises():
    """A turning step's human ankle is 4 cm up one frame after lift-off: drawn to the plant by height
    alone, the robot's sole left it with a 4 cm jump, sliding along the floor in that frame."""
    from harmon.retarget.footing import approach

    n, sole = 30, 0.06
    mask = np.zeros(n, dtype=bool)
    mask[:10] = mask[20:] = True
    ankle = np.zeros((n, 3))
    ankle[:, 2] = sole
    ankle[10:20, 2] = sole + 0.04 + 0.04 * np.sin(np.linspace(0.0, np.pi, 10))  # up 4 cm at once
    ankle[10:20, 1] = np.linspace(0.03, 0.27, 10)  # [m] sideways, 2.7 cm per frame
    ankle[20:, 1] = 0.3
    by_height = ankle.copy()
    approach(by_height, mask, sole, 0.02)
    eased = ankle.copy()
    approach(eased, mask, sole, 0.02, 3.0, 0.01)
    slow = ankle.copy()
    slow[10:20, 1] = np.linspace(0.005, 0.295, 10)  # leaves and reaches its plants at 0.5 cm per frame: as it was
    kept = slow.copy()
    approach(kept, mask, sole, 0.02, 3.0, 0.01)
    assert np.allclose(kept, slow)
    assert by_height[10, 1] == pytest.approx(0.03)  # the jump as it was
    assert eased[10, 1] < 0.01  # [m] the first frame off the plant
    assert np.abs(np.diff(eased[:, 1])).max() < 0.05  # [m] per frame: the swing catches up in the air
    assert 0.29 < eased[19, 1] <= 0.3  # and lands on its next plant from rest
