"""The dynamics filter on motions whose fix is known: standing is left alone, the weight goes over the
stance foot on one leg (upper body unchanged), a hop becomes ballistic, ``--dynamics off`` is off."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.dynamics import DynamicsConfig, filter_result
from harmon.dynamics.filter import filter_motion
from harmon.errors import InputError
from harmon.geometry import smoothstep
from harmon.quality.dynamics import dynamics_quality
from harmon.quality.sample import MotionSample
from tests.dynamics_motions import LIFTED, held, moving, pose

UPPER = ("waist", "head", "left_arm", "right_arm")
BENT = {"hip_pitch_joint": -0.26, "knee_pitch_joint": 0.52, "ankle_pitch_joint": -0.26}  # [rad]


def _left_only(motion) -> np.ndarray:
    stance = np.zeros((motion.num_frames, 2), dtype=bool)
    stance[:, 0] = True
    return stance


def _quality(robot, motion):
    return dynamics_quality(MotionSample.of(motion, robot))


def test_standing_still_is_left_as_it_is(robot):
    motion = held(robot, robot.neutral_joint_pos())
    filtered = filter_motion(motion, robot, np.ones((motion.num_frames, 2), dtype=bool))
    assert np.abs(filtered.shift).max() < 1e-9
    assert np.abs(filtered.motion.joint_pos - motion.joint_pos).max() < 1e-9


def test_on_one_leg_the_weight_goes_over_the_stance_foot(robot):
    stance_knee = {f"left_{j}": v / 2 for j, v in BENT.items()}
    motion = held(robot, pose(robot, **LIFTED, **stance_knee))  # the CoM 6.6 cm beside the stance sole
    before = _quality(robot, motion)
    filtered = filter_motion(motion, robot, _left_only(motion))
    after = _quality(robot, filtered.motion)
    assert before.com_over_stance_share == 0.0 and before.zmp_outside_share == 1.0
    assert after.com_over_stance_share == 1.0 and after.zmp_outside_share == 0.0
    assert after.external_force_mean_pct < 0.5
    # the stance sole stays flat on the floor and still (the motion as a whole starts over the origin
    # again), the arms and head keep their joints
    sole = MotionSample.of(filtered.motion, robot).corners[:, 0]  # (T, 4, 3)
    assert np.abs(sole[..., 2]).max() < 0.003
    assert np.abs(sole - sole[:1]).max() < 1e-3
    assert np.abs(filtered.motion.root_pos[0, :2]).max() < 1e-9
    arms = robot.indices([j for g in UPPER[1:] for j in robot.spec.groups[g]])
    assert np.abs(filtered.motion.joint_pos[:, arms] - motion.joint_pos[:, arms]).max() < 1e-12


def test_a_hop_that_floats_becomes_ballistic(robot):
    knees = {f"{s}_{j}": v for s in ("left", "right") for j, v in BENT.items()}  # a straight knee cannot crouch
    bent = pose(robot, **knees)
    start = held(robot, bent, frames=60).root_pos
    t = np.arange(60)
    lift = 0.06 * (smoothstep((t - 20) / 6.0) - smoothstep((t - 26) / 6.0))  # up 6 cm and down in 0.4 s
    motion = moving(robot, bent, start + np.outer(lift, [0.0, 0.0, 1.0]))
    both = np.zeros((60, 2), dtype=bool)
    before = _quality(robot, motion)
    filtered = filter_motion(motion, robot, both)
    after = _quality(robot, filtered.motion)
    assert before.flight_frames > 3 and before.flight_ballistic_error_cm > 1.0
    assert filtered.schedule.flight.any()
    assert after.flight_ballistic_error_cm < 0.3
    assert np.allclose(filtered.motion.root_pos[:15], motion.root_pos[:15])  # long before take-off: as it was


def test_off_leaves_the_motion_and_says_so(robot):
    from tests.quality_motions import standing

    result, _ = standing()
    off = filter_result(result, robot, DynamicsConfig(dynamics="off"))
    assert off.motion is result.motion
    assert off.report["dynamics"]["config"]["dynamics"] == "off"
    on = filter_result(result, robot)
    assert on.report["dynamics"]["pelvis_shift_max_cm"] < 1.0  # standing: hardly anything to do
    assert on.targets.stance["left"].all() and on.motion.num_frames == result.motion.num_frames


def test_bad_options_are_refused_with_the_option_named():
    with pytest.raises(InputError, match="--dynamics"):
        DynamicsConfig(dynamics="maybe")  # type: ignore[arg-type]
    with pytest.raises(InputError, match="zmp_margin"):
        DynamicsConfig(zmp_margin=0.2)


def test_a_motion_the_legs_cannot_follow_is_left_as_it_was_and_said_so(robot):
    start = held(robot, robot.neutral_joint_pos(), frames=60).root_pos  # straight knees: no crouch to push off
    t = np.arange(60)
    lift = 0.06 * (smoothstep((t - 20) / 6.0) - smoothstep((t - 26) / 6.0))
    motion = moving(robot, robot.neutral_joint_pos(), start + np.outer(lift, [0.0, 0.0, 1.0]))
    filtered = filter_motion(motion, robot, np.zeros((60, 2), dtype=bool))
    assert "sink" in filtered.skipped and "into the floor" in filtered.skipped
    assert filtered.motion is motion
    assert filtered.summary()["applied"] is False


def test_a_motion_that_never_touches_the_floor_is_only_made_ballistic(robot):
    from tests.dynamics_motions import fall

    motion = fall(robot)
    filtered = filter_motion(motion, robot, np.zeros((motion.num_frames, 2), dtype=bool))
    assert filtered.schedule.flight.all()
    assert _quality(robot, filtered.motion).flight_ballistic_error_cm < 0.01


def test_the_feet_go_along_with_a_flight_and_leave_and_reach_their_plants_at_rest():
    from harmon.dynamics.pelvis import flight_carry

    flight = np.zeros(40, dtype=bool)
    flight[10:22] = True
    w = flight_carry(flight)
    assert np.all(w[~flight] == 0.0) and w[15:17].min() > 0.9
    assert w[10] < 0.1 and w[21] < 0.1  # next to the take-off and the touch-down: barely carried


def test_a_generated_jump_takes_off_and_lands_without_an_invisible_push(robot, tmp_path):
    """The filter moves the body back in the air to keep its CoM ballistic; the feet going along all
    the way then landed 2 cm off their plant and were pulled onto it at 0.5 m/s in the last frames,
    which the touch-down frame read as a push of 1.4 body weights."""
    from harmon.pipeline import generate
    from harmon.quality.feet import sole_speed

    motion = generate("a person jumps", tmp_path, robot=robot, render=False, force=True).motion
    sample = MotionSample.of(motion, robot)
    quality = dynamics_quality(sample)
    assert quality.flight_frames > 5
    assert quality.external_force_mean_pct < 5.0  # [% of body weight] (6.0 before)
    assert quality.flight_ballistic_error_cm < 1.0
    low = sample.sole_height.max(axis=1) < 0.005  # both soles down
    landing = np.flatnonzero(np.diff(low.astype(int)) == 1) + 1  # touch-down frames
    assert len(landing) >= 1
    assert sole_speed(sample)[landing].max() < 0.3  # [m/s] horizontal: it lands, it does not slide in


def test_a_captured_foot_pivoting_on_the_floor_stays_on_its_plant_and_the_pelvis_stays_put(shared_data, robot):
    """In the Bandai "call" clip the human turns on a planted foot: 11 degrees of heading off its plant
    with the hip roll on its limit. The planted foot gives up that heading rather than its place."""
    from harmon.motion import load_motion
    from harmon.quality import assess
    from harmon.retarget import retarget

    human = load_motion(next((shared_data / "bandai").glob("dataset-*_call_normal_*.bvh")))
    result = filter_result(retarget(human, robot), robot)
    dynamics = result.report["dynamics"]
    assert dynamics["applied"]
    assert dynamics["planted_foot_error_max_cm"] < 3.0  # 7.9 cm when the heading weighed as much as the tilt
    assert dynamics["pelvis_shift_max_cm"] < 3.0  # 8.3 cm: the pelvis gave way to the missed foot
    quality = assess(result.motion, human, robot=robot, targets=result.targets, touching=result.targets.touching)
    assert quality.metrics["dynamics"]["zmp_outside_share"] <= 0.10  # 0.117 before
