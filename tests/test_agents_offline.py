"""The offline agents: rule-based answers read from the words and from the robot's keypoints."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.agents import LlmOptions, Recorder, make_backend, observe
from harmon.agents.commands import parse_commands
from harmon.agents.offline.goals import parse_goals
from harmon.agents.roles import adjust, classify, fingers, head, judge, split
from harmon.edit.primitives import chain_offset
from harmon.retarget import retarget
from tests.edit_humans import arm_raise_human

OFFLINE = make_backend(LlmOptions())


def _series(keys, n):
    frames = [k.keyframe for k in keys]
    return {
        a: np.interp(np.arange(n), frames, [getattr(k, f"head_{a}") for k in keys]) for a in ("pitch", "yaw", "roll")
    }


def _reversals(x, amplitude):
    extrema = [x[0]]
    for v in x[1:]:
        if (v - extrema[-1]) * (extrema[-1] - (extrema[-2] if len(extrema) > 1 else extrema[-1])) >= 0 and len(
            extrema
        ) > 1:
            extrema[-1] = v
        elif abs(v - extrema[-1]) >= amplitude:
            extrema.append(v)
    return len(extrema) - 2


@pytest.mark.parametrize(
    ("text", "head_words", "hand_words", "body_words"),
    [
        (
            "A man walks forward, looks to his right, then raises his right hand and shakes hands with someone",
            "looks to his right",
            "shakes hands",
            "walks forward, then raises his right hand",
        ),
        (
            "someone nods twice while giving a thumbs up with the left hand",
            "nods twice",
            "thumbs up with the left hand",
            "thumbs up",
        ),
        ("the robot touches its head with the right hand", None, None, "touches its head with the right hand"),
    ],
)
def test_split_keeps_the_words_and_says_nothing_for_missing_parts(text, head_words, hand_words, body_words):
    parts = split(OFFLINE, text)
    for got, want in (
        (parts.head_motion, head_words),
        (parts.hand_motion, hand_words),
        (parts.body_motion, body_words),
    ):
        assert got.startswith("a person")
        assert (want in got) if want else got == "a person does nothing"


def test_head_words_become_the_right_angles_and_counts():
    n, fps = 150, 30.0
    nod = _series(head(OFFLINE, "a person nods three times", n, fps), n)
    assert nod["pitch"].max() >= 10 and np.all(nod["pitch"] >= 0)  # + is down: a nod dips
    assert _reversals(nod["pitch"], 8) >= 4
    shake = _series(head(OFFLINE, "a person shakes his head", n, fps), n)
    assert shake["yaw"].max() > 30 and shake["yaw"].min() < -30
    right = _series(head(OFFLINE, "a person looks to the right", n, fps), n)
    assert right["yaw"].min() <= -40 and np.sum(right["yaw"] < -25) / fps > 1.0
    up = _series(head(OFFLINE, "a person looks up at the sky", n, fps), n)
    assert up["pitch"].min() == -20  # - is up
    tilt = _series(head(OFFLINE, "a person tilts the head to the left", n, fps), n)
    assert tilt["roll"].min() < -10 and tilt["yaw"].max() == 0
    later = _series(head(OFFLINE, "a person waits, then looks left", n, fps), n)
    assert np.all(later["yaw"][: n // 2] == 0) and later["yaw"][n // 2 :].max() > 40


def test_gestures_per_hand_and_interval():
    def pose(entry, side):
        return entry.thumb_rot(side), [entry.bend(side, f) for f in ("thumb", "index", "middle", "ring", "pinky")]

    up = fingers(OFFLINE, "a person gives a thumbs up with the left hand", 90, 4, None)
    assert len(up) == 3
    assert all(pose(e, "left") == ("outward", [0, 90, 90, 90, 90]) for e in up)
    assert all(pose(e, "right") == ("outward", [0, 0, 0, 0, 0]) for e in up)
    v = fingers(OFFLINE, "a person makes a peace sign with the right hand", 90, 4, None)[1]
    assert pose(v, "right") == ("inward", [90, 0, 0, 90, 90])
    late = fingers(
        OFFLINE, "a person waves in the first half, then makes fists with both hands in the second half", 90, 5, None
    )
    assert [e.bend("right", "index") for e in late] == [0, 0, 90, 90] and late[3].bend("left", "ring") == 90
    count = fingers(OFFLINE, "a person counts to three on the right hand", 90, 4, None)
    assert [sum(e.bend("right", f) == 0 for f in ("index", "middle", "ring", "pinky")) for e in count] == [1, 2, 3]


@pytest.mark.parametrize(
    ("text", "ok"),
    [
        ("a person raises the right hand above the head", True),
        ("a person puts both hands on the hips", True),
        ("a person moves the left hand to the left", True),
        ("a person makes a fist with the right hand", False),  # no place named
        ("a person gives a thumbs up with the left hand", False),  # "up" of a gesture is no direction
        ("a person walks forward and raises the right hand", False),  # not limbs only
        ("a person punches forward with the right fist", False),  # fast
        ("a person does nothing", False),
    ],
)
def test_classify_follows_the_three_criteria(text, ok):
    assert classify(OFFLINE, text).judge is ok


def test_goals_from_spatial_phrases():
    goals = {(g.side, g.kind, g.place) for g in parse_goals("a person covers the face with both hands")}
    assert goals == {("left", "near", "face"), ("right", "near", "face")}
    goals = {
        (g.side, g.kind)
        for g in parse_goals("a person raises the left arm to the side and moves the right hand to the left")
    }
    assert goals == {("left", "outward"), ("right", "across")}


@pytest.fixture(scope="module")
def side_raise(robot):
    return retarget(arm_raise_human(robot, "r", peak_deg=70.0), robot).motion


def test_judge_measures_and_adjust_chooses_primitives_that_close_the_gap(robot, side_raise, tmp_path):
    obs = observe(side_raise, robot)
    high = judge(OFFLINE, "a person raises the right hand above the head", obs, [], 0, Recorder(tmp_path))
    assert high.success is False and "right (green)" in high.suggestion and "frames 1, 2" in high.suggestion
    side = judge(OFFLINE, "a person raises the right arm to the side", obs, [], 0)
    assert side.success is True
    plan = adjust(OFFLINE, "a person raises the right hand above the head", high.suggestion, obs, [], 1)
    assert [e.movement.right_wrist for e in plan][::3] == ["no_change", "no_change"]
    for i in (1, 2):  # the chained primitives raise the hand toward above the head, within the arm's reach
        chain = parse_commands(plan[i].movement.right_wrist)
        assert chain[0].name == "move_up"
        moved = obs.world["right_hand"][i] + chain_offset(chain, "right", obs, i)
        assert moved[2] > obs.world["right_hand"][i][2] + 0.3
        assert moved[2] > obs.world["head"][i][2] - 0.02
        assert np.linalg.norm(moved - obs.world["right_shoulder"][i]) < 0.62
    assert all(e.movement.left_wrist == "no_change" for e in plan)
    flex = adjust(OFFLINE, "a person raises the right hand above the head", high.suggestion, obs, [], 1, "flexible")
    gap = obs.points["head"][1, 2] + 0.12 - obs.hand("right")[1, 2]
    assert gap > 0.3 and flex[1].movement.right_wrist == f"move_up:0.3;move_up:{gap - 0.3:.3g}"  # chained past 30 cm
    head_plan = adjust(OFFLINE, "a person touches the head with the right hand", "", obs, [], 1)
    chain = parse_commands(head_plan[1].movement.right_wrist)
    moved = obs.world["right_hand"][1] + chain_offset(chain, "right", obs, 1)
    before = np.linalg.norm(obs.world["right_hand"][1] - obs.world["head"][1])
    assert before - np.linalg.norm(moved - obs.world["head"][1]) > 0.3  # 30+ cm closer to the head


def test_with_the_generators_cues_split_head_and_fingers_answer_from_them():
    from harmon.agents.cued import CuedBackend
    from harmon.agents.offline.fingers import FIST, THUMBS_UP, counting_pose
    from harmon.cues import HandCue, HeadCue, MotionCues

    cues = MotionCues(
        duration=6.0,
        head=(HeadCue(kind="look", start=3.0, end=5.5, direction="right", yaw=-50.0, phrase="looks"),),
        hands=(
            HandCue(gesture="thumbs_up", side="left", start=0.2, end=2.8, phrase="thumbs_up"),
            HandCue(gesture="fingers", side="right", start=3.2, end=5.8, count=3, phrase="show finger"),
        ),
    )
    cued = CuedBackend(OFFLINE, cues)
    text = "a person looks about, then raises a fist"  # the words say otherwise: the cues win
    parts = split(cued, text)
    assert parts.head_motion == "a person looks right from 3.0 s to 5.5 s"
    assert parts.hand_motion.startswith("a person shows thumbs up with the left hand from 0.2 s to 2.8 s")
    assert parts.body_motion == split(OFFLINE, text).body_motion
    keys = head(cued, parts.head_motion, num_frames=181, fps=30.0)
    yaw = _series(keys, 181)["yaw"]
    assert np.abs(yaw[:85]).max() < 1.0  # still before the cue (3.0 s)
    assert yaw[105:150].max() < -45.0  # looking right during it (after easing in)
    poses = fingers(cued, parts.hand_motion, num_frames=181, num_sampled=3, grid=None)
    first, second = poses
    assert first.left_index == THUMBS_UP.bends[1] and first.right_index == 0.0
    assert (second.right_index, second.right_ring) == (counting_pose(3).bends[1], counting_pose(3).bends[3])
    assert second.left_index == 0.0 and FIST.bends[1] not in (first.right_index, second.left_index)


def test_without_cues_nothing_changes_and_no_cue_means_nothing_to_do():
    from harmon.agents.cued import CuedBackend
    from harmon.cues import MotionCues

    text = "a person nods twice while giving a thumbs up"
    quiet = CuedBackend(OFFLINE, MotionCues(duration=4.0))
    assert split(quiet, text).head_motion == "a person does nothing"
    assert split(quiet, text).hand_motion == "a person does nothing"
    assert split(OFFLINE, text).head_motion.startswith("a person nods twice")
