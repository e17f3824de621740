"""The composer's motions as the robot performs them: distances in metres on the robot, the way back
to the start, path shapes and their sizes, the head level. Measured on the retargeted motion with
the evaluation signals (``shared/eval/README.md``), not on the plan."""

from __future__ import annotations

import functools
import json

import numpy as np
import pytest

from harmon.evaluate.signals import Signals
from harmon.motion.generators.composer import ComposerGenerator
from harmon.pipeline import generate
from harmon.retarget import retarget
from harmon.robots import available, load_robot

BUILT_IN = tuple(available())


@functools.cache
def _model(robot: str):
    return load_robot(robot)


def _signals(text: str, robot: str = "gr1t1") -> Signals:
    """The composer's motion for ``text``, made for and retargeted onto ``robot``."""
    model = _model(robot)
    human = ComposerGenerator().for_robot(model).generate(text).human
    return Signals(retarget(human, model).motion, robot=model)


def _robots(g1_spec) -> list[str]:
    return [*BUILT_IN, str(g1_spec)]


def test_metres_said_are_metres_on_every_robot_whatever_its_size(g1_spec):
    """The fit scales the body's path by the robot's leg length (0.89 on the GR1, 1.09 on the GR3): two
    metres in the text still end two metres ahead."""
    for robot in _robots(g1_spec):
        s = _signals("a person walks forward two meters", robot)
        assert s["root.x"][-1] == pytest.approx(2.0, abs=0.1), robot
        assert abs(s["root.y"][-1]) < 0.1, robot


def test_walking_back_to_the_start_returns_there_on_every_robot(g1_spec):
    for robot in _robots(g1_spec):
        s = _signals("a person walks forward three meters, turns around and walks back to the start", robot)
        assert s["root.x"].max() == pytest.approx(3.0, abs=0.15), robot
        assert np.hypot(s["root.x"][-1], s["root.y"][-1]) < 0.3, robot
        assert abs(s["root.yaw"][-1]) == pytest.approx(180.0, abs=20.0), robot  # it walked back facing home


@pytest.mark.parametrize(
    "text",
    [
        "a person walks four meters and then walks back",  # backward, the whole way out
        "a person jogs to the left for two meters, then goes back to the starting point",
        "someone walks in a half circle and returns to where they started",
    ],
)
def test_back_means_back_where_the_body_came_from_however_far_it_went(text):
    s = _signals(text)
    assert np.hypot(s["root.x"], s["root.y"]).max() > 1.4  # it went somewhere
    assert np.hypot(s["root.x"][-1], s["root.y"][-1]) < 0.3


def test_walking_backward_with_nothing_to_go_back_to_still_walks_backward():
    s = _signals("a person walks back")
    assert s["root.x"][-1] < -0.8


def test_a_zigzag_swings_from_side_to_side_on_its_way_forward():
    s = _signals("a person walks in a zigzag")
    y = s["root.y"]
    assert s["root.x"][-1] > 1.5
    highs = np.flatnonzero((y[1:-1] > y[:-2]) & (y[1:-1] >= y[2:]) & (y[1:-1] > 0.2))
    assert len(highs) >= 2  # out to one side twice, back between
    assert np.ptp(s["root.yaw"]) > 50.0


def test_a_zigzag_as_wide_as_said():
    s = _signals("a person walks six meters in a zigzag one meter wide")
    assert s["root.x"][-1] == pytest.approx(6.0, abs=0.4)
    assert np.ptp(s["root.y"]) == pytest.approx(1.0, abs=0.2)


def test_a_figure_eight_loops_both_ways_and_ends_where_it_began():
    s = _signals("a person walks in a figure eight")
    yaw, y = s["root.yaw"], s["root.y"]
    assert yaw.max() > 300.0 and abs(yaw[-1]) < 20.0  # one loop to the left, then one back to the right
    assert y.max() > 0.8 and y.min() < -0.8  # a loop on each side of the start
    assert np.hypot(s["root.x"][-1], y[-1]) < 0.3


def test_a_figure_eight_of_the_size_said_and_the_way_said():
    s = _signals("a person walks clockwise in a figure eight four meters long")
    assert np.ptp(s["root.y"]) == pytest.approx(4.0, abs=0.3)
    assert s["root.yaw"].min() < -300.0  # the first loop turns right


@pytest.mark.parametrize(
    ("text", "turn"), [("a person walks one and a half circles", 540.0), ("a person walks two circles", 720.0)]
)
def test_circles_counted_with_halves(text, turn):
    s = _signals(text)
    assert s["root.yaw"][-1] == pytest.approx(turn, abs=10.0)
    half = turn % 360.0 == 180.0
    ends_away = np.hypot(s["root.x"][-1], s["root.y"][-1])
    assert (ends_away > 1.2) if half else (ends_away < 0.3)  # half a circle more: across the circle


def test_a_circle_of_the_radius_said():
    s = _signals("a person walks in a circle with a radius of two meters")
    assert np.ptp(s["root.y"]) == pytest.approx(4.0, abs=0.3)
    assert np.ptp(s["root.x"]) == pytest.approx(4.0, abs=0.3)


def test_a_spiral_winds_inward_and_a_spiral_outward_unwinds():
    inward = _signals("a person walks in a spiral")
    outward = _signals("a person walks in a spiral outward")
    for s in (inward, outward):
        assert abs(s["root.yaw"][-1]) > 600.0
    half = len(inward["root.x"]) // 2

    def extent(s, part):
        return np.ptp(s["root.x"][part]) + np.ptp(s["root.y"][part])

    assert extent(inward, slice(half, None)) < 0.75 * extent(inward, slice(None, half))
    n = len(outward["root.x"]) // 2
    assert extent(outward, slice(n, None)) > 1.4 * extent(outward, slice(None, n))


@pytest.mark.parametrize(
    "text",
    [
        "a person walks forward",
        "a person waves with the right hand",
        "a person squats down",
        "a person bows",
        "a person jumps",
        "a person picks up a box from the floor",
        "a person runs in a circle",
    ],
)
def test_the_head_stays_level_unless_the_text_moves_it(text, tmp_path):
    """The composer's head sits on its neck the way the robot's head sits on its torso (it was 31 to
    33 degrees down in every motion), and with no head motion in the text the editing stage holds
    it level whatever the torso does."""
    retargeted = _signals(text)["head.pitch"]
    # the retargeted head alone: level up to the IK's compromises (16 deg at most, picking up a box
    # with the head joints held to their speed changes; the bug was 31-33 deg in every motion)
    assert np.abs(retargeted).max() < 20.0
    motion = generate(text, tmp_path / "out", robot=_model("gr1t1"), render=False).motion
    pitch = Signals(motion, robot=_model("gr1t1"))["head.pitch"]
    assert np.abs(pitch).max() < 5.0


def _generated(text: str, tmp_path, robot: str = "gr1t1"):
    """``harmon generate``'s motion (editing included: the head and fingers come from it)."""
    motion = generate(text, tmp_path / "out", robot=_model(robot), render=False).motion
    return motion, Signals(motion, robot=_model(robot))


def _max_speeds(motion, robot: str, group: str) -> list[tuple[float, float]]:
    """(fastest [rad/s], URDF limit [rad/s]) of every joint of a group."""
    model = _model(robot)
    out = []
    for joint in model.spec.groups[group]:
        q = motion.column(joint)
        out.append((float(np.abs(np.diff(q)).max() * motion.fps), float(model.velocity[model.index(joint)])))
    return out


@pytest.mark.parametrize("robot", ["gr1t1", "gr1t2", "gr3"])
@pytest.mark.parametrize("text", ["a person nods while looking left", "a person nods and looks to the left"])
def test_a_nod_during_a_look_nods_about_the_held_look(text, robot, tmp_path):
    """The look is held (not a one-frame jump to 50 degrees and back) and the nods ride on it."""
    motion, s = _generated(text, tmp_path, robot)
    yaw, pitch = s["head.yaw"], s["head.pitch"]
    looking = yaw > 30.0
    assert looking.sum() / motion.fps > 1.0
    nodding = pitch[looking]
    assert nodding.max() - nodding.min() > 8.0  # the nods happen while looking left
    assert np.abs(np.diff(yaw)).max() * motion.fps < 300.0  # [deg/s] eased into the look
    for fastest, limit in _max_speeds(motion, robot, "head"):
        assert fastest <= limit


def test_head_circles_swing_pitch_and_roll_a_quarter_turn_apart(tmp_path):
    motion, s = _generated("a person slowly rolls the head in a circle twice", tmp_path)
    pitch, roll = s["head.pitch"], s["head.roll"]
    assert np.ptp(pitch) > 15.0 and np.ptp(roll) > 15.0
    # a circle, not a nod: when the pitch is at its extremes the head is level sideways, and the reverse
    down = np.argmin(pitch)
    assert abs(roll[down]) < 0.5 * np.abs(roll).max()
    for fastest, limit in _max_speeds(motion, "gr1t1", "head"):
        assert fastest <= limit


@pytest.mark.parametrize(("text", "bows"), [("a person bows the head three times", 3), ("a person bows the head", 1)])
def test_bows_of_the_head_are_counted(text, bows, tmp_path):
    _, s = _generated(text, tmp_path)
    down = s["head.pitch"] < -12.0
    assert int(np.sum(np.diff(down.astype(int)) == 1)) == bows
    assert s["torso.pitch"].max() < 10.0  # the head bows, not the body


@pytest.mark.parametrize(("text", "nods"), [("a person nods three times", 3), ("a person nods twice", 2)])
def test_counted_nods(text, nods, tmp_path):
    _, s = _generated(text, tmp_path)
    down = s["head.pitch"] < -8.0
    assert int(np.sum(np.diff(down.astype(int)) == 1)) == nods


@pytest.mark.parametrize(
    ("text", "moved", "still"),
    [
        ("a person brings the right hand to the face", "right", "left"),
        ("she brings the left hand up to the face", "left", "right"),  # up to the face: not raised above it
    ],
)
def test_one_named_hand_to_the_face_moves_only_that_hand(text, moved, still, tmp_path):
    _, s = _generated(text, tmp_path)
    assert s[f"dist.{moved}_hand.head"].min() < 0.25
    assert s[f"pos.{moved}_hand.z"].max() < s["pos.head.z"].max() + 0.1  # at the face, not overhead
    other = np.stack([s[f"pos.{still}_hand.{a}"] for a in "xyz"], axis=1)
    assert np.linalg.norm(other - other[0], axis=1).max() < 0.08  # the other hand stays where it hangs


@pytest.mark.parametrize("text", ["a person holds the hands together in front of the chest", "a person prays"])
def test_hands_held_together_meet_in_front_of_the_chest_not_overhead(text, tmp_path):
    motion, s = _generated(text, tmp_path)
    together = s["dist.left_hand.right_hand"] < 0.15
    assert together.sum() / motion.fps > 1.0
    for side in ("left", "right"):
        z = s[f"pos.{side}_hand.z"][together]
        assert np.all(z < s["pos.left_shoulder.z"][together])  # not raised overhead
        assert np.all(z > s["root.z"][together])  # in front of the chest, above the pelvis
        assert np.all(s[f"pos.{side}_hand.x"][together] > 0.15)


def test_arms_bent_bend_the_arms_not_the_torso(tmp_path):
    _, bent = _generated("a person walks with the arms bent", tmp_path / "bent")
    _, plain = _generated("a person walks forward", tmp_path / "plain")
    for side in ("left", "right"):
        reach = f"dist.{side}_shoulder.{side}_hand"
        middle = slice(len(bent[reach]) // 4, 3 * len(bent[reach]) // 4)
        assert np.median(bent[reach][middle]) < np.median(plain[reach]) - 0.1
    assert bent["torso.pitch"].max() < 12.0
    assert bent["root.x"][-1] > 1.0  # and it walks


def test_jabs_come_from_the_lead_hand_and_the_hook_from_the_right(tmp_path):
    text = "a person throws a jab jab then a right hook"
    result = generate(text, tmp_path / "out", robot=_model("gr1t1"), render=False)
    s = Signals(result.motion, robot=_model("gr1t1"))
    jabs = s["pos.left_hand.x"] > 0.35
    assert int(np.sum(np.diff(jabs.astype(int)) == 1)) == 2  # two jabs with the left
    hook = (s["pos.right_hand.y"] > -0.05) & (s["pos.right_hand.x"] > 0.2)  # the right fist swung across
    assert hook.any()
    assert s["pos.right_hand.x"][~hook].max() < 0.40  # and no straight right (the jabs reach 0.55 m)
    assert not any("not understood" in n for n in result.notes)


def test_picking_up_a_box_from_the_floor_takes_both_hands_down_to_it(tmp_path):
    _, s = _generated("a person picks up a box from the floor", tmp_path)
    low = (s["pos.left_hand.z"] < 0.3) & (s["pos.right_hand.z"] < 0.3)
    assert low.any()
    assert s["pos.left_hand.z"][-1] > 0.6  # and stands up again


def _takeoffs(s: Signals) -> int:
    feet = np.minimum(s["pos.left_foot.z"], s["pos.right_foot.z"])
    air = feet > feet[0] + 0.03
    return int(np.sum(np.diff(air.astype(int)) == 1))


@pytest.mark.parametrize(
    ("text", "jumps", "way"),
    [
        ("a person jumps forward three times and backward twice", 5, "root.x"),
        ("someone jumps three times to the left and then two times to the right", 5, "root.y"),
        ("a person jumps thre times", 3, None),  # a misspelt number word
    ],
)
def test_counted_jumps_keep_their_counts(text, jumps, way, tmp_path):
    _, s = _generated(text, tmp_path)
    assert _takeoffs(s) == jumps
    if way is not None:
        out = s[way].max()
        assert out > 0.6  # three jumps one way (forward, or to the left)
        assert s[way][-1] < out - 0.3  # then back the other way


def test_jumping_jacks_end_complete(tmp_path):
    _, s = _generated("a person does three jumping jacks", tmp_path)
    assert _takeoffs(s) == 6  # out and in, three times
    assert abs(s["pos.left_foot.y"][-1] - s["pos.right_foot.y"][-1]) < 0.35  # feet together again
    for side in ("left", "right"):
        z = s[f"pos.{side}_hand.z"]
        assert z.max() > s["pos.head.z"].max()  # the arms went up
        assert z[-1] < s[f"pos.{side}_shoulder.z"][-1] - 0.2  # and came down


def test_the_starting_point_is_a_place_not_a_pointing_gesture(tmp_path):
    text = "a person walks forward two meters and then walks back to the starting point"
    result = generate(text, tmp_path / "o", robot=_model("gr1t1"), render=False)
    s = Signals(result.motion, robot=_model("gr1t1"))
    assert "point" not in [a["kind"] for a in json.loads((tmp_path / "o" / "plan.json").read_text())["plan"]["actions"]]
    assert s["pos.right_hand.z"].max() < s["pos.right_shoulder.z"].min()  # no arm raised to point
    assert np.hypot(s["root.x"][-1], s["root.y"][-1]) < 0.3


def test_sitting_down_on_a_chair_sits_once(tmp_path):
    _, s = _generated("a person sits down on a chair", tmp_path)
    low = s["root.z"] < s["root.z"][0] - 0.2
    assert int(np.sum(np.diff(low.astype(int)) == 1)) == 1
