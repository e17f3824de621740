"""Self-collision metric: a standing robot is clear; an arm swung into the torso is not."""

from __future__ import annotations

import numpy as np

from harmon.quality.collision import collision_quality
from harmon.quality.sample import MotionSample
from tests.quality_motions import standing, with_joint


def test_standing_is_free_of_self_collision(robot):
    result, _ = standing()
    coll = collision_quality(MotionSample.of(result.motion, robot))
    assert coll.frames == 0 and coll.pairs == ()


def test_an_arm_folded_into_the_body_collides_and_names_its_links(robot):
    result, _ = standing()
    n = result.motion.num_frames
    motion = with_joint(
        result.motion,
        robot,
        "left_shoulder_roll_joint",
        np.full(n, robot.lower[robot.index("left_shoulder_roll_joint")]),
    )
    motion = with_joint(motion, robot, "left_shoulder_yaw_joint", np.full(n, -1.5))
    motion = with_joint(motion, robot, "left_elbow_pitch_joint", np.full(n, -2.2))
    coll = collision_quality(MotionSample.of(motion, robot))
    assert coll.frames == n and coll.share == 1.0
    assert coll.max_depth_cm > 0.5
    assert any("left" in p or p.startswith("L_") for p in coll.pairs), coll.pairs
