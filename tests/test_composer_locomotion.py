"""Walking, running and turning go where the words say, on planted, non-sliding feet."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.ndimage import gaussian_filter1d

from harmon.skeleton import INDEX
from tests.composer_geometry import heading, motion, planted_slide, travel


def test_walking_ahead_covers_metres_facing_forward():
    j, _ = motion("the robot strolls ahead")
    d = travel(j)
    assert d[-1, 0] > 2.0  # [m]
    assert abs(d[-1, 1]) < 0.15
    assert abs(heading(j)[-1]) < 10.0  # [deg]


def test_walking_a_given_distance_and_steps():
    j, _ = motion("a man walks four meters forward")
    assert travel(j)[-1, 0] == pytest.approx(4.0, abs=0.15)
    j, _ = motion("someone takes three steps backwards")
    assert -2.5 < travel(j)[-1, 0] < -0.6


def test_backward_and_sideways_walking():
    j, _ = motion("she walked backwards slowly")
    assert travel(j)[-1, 0] < -0.8
    assert abs(heading(j)[-1]) < 10.0
    j, _ = motion("a person shuffles sideways to the right")
    assert travel(j)[-1, 1] < -0.5  # right is -y
    assert abs(travel(j)[-1, 0]) < 0.2


def test_circle_is_a_full_turn_back_near_the_start():
    j, _ = motion("someone walks around in a circle clockwise")
    assert heading(j)[-1] < -330.0
    assert np.linalg.norm(travel(j)[-1]) < 0.35
    radius = np.linalg.norm(travel(j) - travel(j).mean(axis=0), axis=1)
    assert radius.max() > 0.6


@pytest.mark.parametrize(
    "text", ["a person walks in a circle", "a person walks in a figure eight", "a person walks in a spiral"]
)
def test_curves_are_walked_slowly_enough_to_lean_into(text):
    """On a curve the body must lean in, its ZMP moving out by ``height * a / g``: a 0.9 m circle at
    the walking pace of 1.1 m/s asks for 1.3 m/s^2 sideways, which no standing foot can hold."""
    j, _ = motion(text)
    fps = 30.0  # the composer's frame rate
    ground = gaussian_filter1d(j[:, INDEX["pelvis"], :2], 0.5 * fps, axis=0)  # [m] without the sway of the steps
    vel = np.gradient(ground, axis=0) * fps
    acc = np.gradient(vel, axis=0) * fps
    speed = np.linalg.norm(vel, axis=1)
    sideways = np.abs(vel[:, 0] * acc[:, 1] - vel[:, 1] * acc[:, 0]) / np.maximum(speed, 1e-6)  # [m/s^2]
    cruising = speed > 0.5 * speed.max()
    assert np.percentile(sideways[cruising], 90) < 0.75  # [m/s^2] (0.6 planned)
    assert speed.max() < 1.0  # [m/s] slower than a straight walk's 1.1


def test_a_straight_walk_keeps_its_pace():
    j, _ = motion("a person walks forward", duration=4.0)
    speed = np.linalg.norm(np.diff(travel(j), axis=0), axis=1) * 30.0
    assert np.median(speed[30:90]) > 1.0  # [m/s]


def test_turning_on_the_spot_keeps_the_feet_apart():
    """Hips turning over feet set at walking width would bring the thighs together."""
    j, _ = motion("a person turns around")
    apart = np.linalg.norm(j[:, INDEX["l_ankle"], :2] - j[:, INDEX["r_ankle"], :2], axis=1)
    turning = np.abs(np.gradient(heading(j))) * 30.0 > 60.0  # [deg/s]
    assert apart[turning].min() > 0.18  # [m] (0.14 standing)
    assert apart[-1] > 0.25  # [m] the last step sets the feet 0.28 m apart


@pytest.mark.parametrize(
    ("text", "angle"),
    [("a person turns around", 180.0), ("he turns to his right", -90.0), ("the robot rotates 45 degrees left", 45.0)],
)
def test_turning_on_the_spot(text, angle):
    j, _ = motion(text)
    assert heading(j)[-1] == pytest.approx(angle, abs=12.0)
    assert np.linalg.norm(travel(j)[-1]) < 0.2


def test_running_is_faster_with_a_flight_phase():
    j, _ = motion("a person runs forward", duration=3.0)
    walk, _ = motion("a person walks forward", duration=3.0)
    assert travel(j)[-1, 0] > 1.8 * travel(walk)[-1, 0]
    feet = j[:, [INDEX["l_foot"], INDEX["r_foot"], INDEX["l_ankle"], INDEX["r_ankle"]], 2]
    airborne = (feet[:, 0] > 0.02) & (feet[:, 1] > 0.02)
    assert airborne.sum() >= 5  # both toes off the floor in several frames


@pytest.mark.parametrize(
    "text",
    [
        "a person walks forward",
        "someone jogs in a circle",
        "a person turns around",
        "the robot steps to the left",
        "a woman walks backward",
    ],
)
def test_planted_feet_do_not_slide_and_stay_on_the_floor(text):
    j, _ = motion(text)
    assert planted_slide(j) < 0.01  # [m/s]
    assert j[:, [INDEX["l_foot"], INDEX["r_foot"]], 2].min() > -0.005
    # feet alternate: each foot leaves the floor at least once
    for toe in (INDEX["l_foot"], INDEX["r_foot"]):
        assert j[:, toe, 2].max() > 0.02


def test_arms_swing_opposite_to_the_legs_while_walking():
    j, _ = motion("a person walks forward")
    lw = j[:, INDEX["l_wrist"], 0] - j[:, INDEX["pelvis"], 0]
    rw = j[:, INDEX["r_wrist"], 0] - j[:, INDEX["pelvis"], 0]
    la = j[:, INDEX["l_ankle"], 0] - j[:, INDEX["pelvis"], 0]
    mid = slice(len(j) // 4, 3 * len(j) // 4)
    assert np.corrcoef(lw[mid] - rw[mid], la[mid])[0, 1] < -0.5  # left hand back when the left foot is ahead
    assert np.ptp(lw[mid]) > 0.1


def test_walking_then_turning_happens_in_that_order():
    j, plan = motion("a person walks forward and then turns right")
    walk, _turn = plan["actions"]
    i = int(walk["end"] * 30)
    assert travel(j)[i, 0] > 1.5 and abs(heading(j)[i]) < 10.0
    assert heading(j)[-1] < -70.0


def test_pushed_from_behind_stumbles_forward():
    j, _ = motion("the person gets pushed from behind")
    assert travel(j)[-1, 0] > 0.25
    j, _ = motion("a person receives a push from the front")
    assert travel(j)[-1, 0] < -0.25
