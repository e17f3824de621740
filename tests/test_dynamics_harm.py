"""The filter's harm rules: a flight broken in two and a sole pushed past the contract's depth."""

from __future__ import annotations

import numpy as np

from harmon.dynamics.harm import depth_harm, flight_harm, takeoffs


def _hop(t: np.ndarray, centre: float, dip: float = 0.0) -> np.ndarray:
    """(T, 2) [m] both soles 6 cm up at ``centre`` [s], an arc 0.3 s long, sinking by ``dip`` mid-air."""
    arc = np.clip(1.0 - ((t - centre) / 0.15) ** 2, 0.0, None) * 0.06
    arc -= dip * np.exp(-(((t - centre) / 0.03) ** 2)) * (arc > 0)
    return np.stack([arc, arc], axis=1)


def test_two_hops_are_two_takeoffs_at_every_level():
    t = np.arange(0, 2, 1 / 30)
    height = _hop(t, 0.5) + _hop(t, 1.3)
    assert [takeoffs(height, level) for level in (0.01, 0.03, 0.05)] == [2, 2, 2]
    assert flight_harm(height, height) == ""


def test_a_hop_that_dips_to_the_floor_in_mid_air_breaks_into_two():
    t = np.arange(0, 2, 1 / 30)
    before = _hop(t, 0.5)
    after = _hop(t, 0.5, dip=0.055)
    assert "2 take-offs" in flight_harm(before, after) and "not 1" in flight_harm(before, after)


def test_a_sole_pushed_past_two_centimetres_is_harm_and_one_already_there_is_not():
    before = np.zeros((10, 2))
    after = before.copy()
    after[4, 1] = -0.025
    assert "2.5 cm into the floor" in depth_harm(before, after)
    assert depth_harm(after, after) == ""  # as deep as it was
    after[4, 1] = -0.015
    assert depth_harm(before, after) == ""  # within the contract


def test_a_knee_driven_past_its_velocity_limit_is_harm_and_one_within_it_is_not():
    from harmon.dynamics.harm import speed_harm
    from harmon.robots import load_robot
    from tests.dynamics_motions import held

    robot = load_robot("gr1t1")
    still = held(robot, robot.neutral_joint_pos(), frames=30)
    knee = robot.indices(["left_knee_pitch_joint"])[0]
    limit = float(robot.velocity[knee])  # [rad/s]
    for share, harmful in ((1.2, True), (0.9, False)):
        joints = still.joint_pos.copy()
        col = list(still.joint_names).index("left_knee_pitch_joint")
        joints[15:, col] += share * limit / still.fps  # one frame's step at that share of the limit
        bent = robot.make_motion(still.fps, joints, still.root_pos, still.root_quat)
        reason = speed_harm(robot, still, bent)
        assert bool(reason) is harmful
        if harmful:
            assert "left_knee_pitch_joint" in reason and f"{1.2 * limit:.2f} rad/s" in reason
