"""Self-collision avoidance: arms abducted just enough that the pose sent to the robot is free."""

from __future__ import annotations

import numpy as np

from harmon.execute.avoidance import AvoidanceConfig
from harmon.execute.collisions import check_self_collisions
from harmon.execute.plan import PlanConfig, plan_execution
from harmon.robots import load_robot
from harmon.robots.self_collision import self_collision_model
from tests.robot_motions import make_motion, smoothstep, standing_joints

ROBOT = load_robot("gr1t1")


def _hands_through_each_other(inward: float):
    fps = 20.0
    t = np.arange(50) / fps
    q = standing_joints(len(t))
    reach = smoothstep(t, 0.0, 1.0) - smoothstep(t, 1.6, 2.4)
    for side, sign in (("left", 1.0), ("right", -1.0)):
        q[:, ROBOT.index(f"{side}_shoulder_pitch_joint")] = -1.3 * reach
        q[:, ROBOT.index(f"{side}_shoulder_yaw_joint")] = -sign * inward * reach  # forearms turned inward
        q[:, ROBOT.index(f"{side}_elbow_pitch_joint")] = -0.9 * reach
    return make_motion(q, fps=fps)


def _closest_hand_gap(plan) -> float:
    """[m] smallest distance between any left-hand and any right-hand collision shape over the plan."""
    model = self_collision_model(ROBOT)
    pairs = [k for k in model.active if {model.parts[i] for i in model.pair_index[k]} == {"left_hand", "right_hand"}]
    q = ROBOT.to_q(plan.root_pos, plan.root_quat, plan.joints.targets)
    return min((d.distance for qt in q for d in model.distances(qt, within=np.inf, pairs=pairs)), default=np.inf)


def test_hands_stop_short_of_each_other_instead_of_passing_through():
    motion = _hands_through_each_other(0.4)  # palms pushed a few centimetres into each other
    raw = plan_execution(motion, ROBOT, PlanConfig(avoidance=AvoidanceConfig(enabled=False)))
    assert "left_hand/right_hand" in check_self_collisions(raw.whole_body_motion(), ROBOT).summary()["frames_by_parts"]
    plan = plan_execution(motion, ROBOT)
    after = check_self_collisions(plan.whole_body_motion(), ROBOT)
    assert after.frames_in_collision == 0
    report = plan.avoidance
    assert report["ticks_adjusted"] > 0 and report["ticks_unresolved"] == 0
    assert 0 < report["max_offset_deg"]["left"] <= 25.0 and 0 < report["max_offset_deg"]["right"] <= 25.0
    assert _closest_hand_gap(plan) < 0.05  # the hands still come together, within 5 cm
    roll = plan.joints.targets[:, ROBOT.index("left_shoulder_roll_joint")]
    assert abs(np.rad2deg(roll[0])) < 0.5 and roll.max() > 0  # outward only around the contact


def test_forearms_crossed_too_far_to_free_are_left_and_reported():
    plan = plan_execution(_hands_through_each_other(0.9), ROBOT)
    assert plan.avoidance["ticks_unresolved"] > 0
    after = check_self_collisions(plan.whole_body_motion(), ROBOT)
    assert after.frames_in_collision > 0 and any(p.parts == "left_hand/right_hand" for p in after.pairs)


def test_poses_free_of_collision_are_left_alone():
    q = standing_joints(40)
    q[:, ROBOT.index("right_shoulder_roll_joint")] = -1.2
    plan = plan_execution(make_motion(q), ROBOT)
    assert plan.avoidance["ticks_adjusted"] == 0
    assert np.allclose(plan.joints.targets[:, ROBOT.index("right_shoulder_roll_joint")], -1.2)
