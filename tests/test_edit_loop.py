"""The whole editing stage against a scripted model on 127.0.0.1: what the robot does afterwards."""

from __future__ import annotations

import json

import numpy as np
import pytest

from harmon.agents.observation import sample_frames
from harmon.edit import edit_motion
from harmon.edit.compose import with_joints
from harmon.edit.fingers import finger_joints
from harmon.retarget import retarget
from harmon.retarget.curled_hands import clear_curled_hands
from tests.chat_server import ChatServer, Reply
from tests.edit_humans import arm_raise_human

KEY = "sk-loop-test-key-0099"
TEXT = "a person raises the right hand to the side, gives a thumbs up and looks to the left"
FINGER_KEYS = [f"{s}_{f}" for s in ("left", "right") for f in ("thumb", "index", "middle", "ring", "pinky")]


@pytest.fixture(autouse=True)
def _key(monkeypatch):
    monkeypatch.setenv("HARMON_LLM_API_KEY", KEY)


@pytest.fixture(scope="module")
def raised(robot):
    """Right arm rising sideways to 70 degrees over 1 s, held 1 s, lowered (90 frames at 30 fps)."""
    return retarget(arm_raise_human(robot, "r", peak_deg=70.0), robot)


def _fingers(right_up: bool) -> dict:
    entry = {k: 0 for k in FINGER_KEYS} | {"left_thumb_rot": "outward", "right_thumb_rot": "outward"}
    if right_up:
        entry |= {"right_index": 90, "right_middle": 90, "right_ring": 90, "right_pinky": 90}
    return entry


def _adjust(right_at: dict[int, str]) -> str:
    return json.dumps(
        [
            {
                "frame": i,
                "reasoning": "scripted",
                "movement": {"left_wrist": "no_change", "right_wrist": right_at.get(i, "no_change")},
            }
            for i in range(4)
        ]
    )


def script_for(
    judge_success: list[bool],
    adjust_cmds: dict[int, str],
    classify_ok: bool = True,
    wait: float = 0.0,
    every: float = 0.0,
):
    """Scripted answers; ``wait`` [s] delays head, fingers and classify, ``every`` [s] every request."""
    split = {
        "head_motion": "a person looks to the left",
        "hand_motion": "a person gives a thumbs up with the right hand",
        "body_motion": "a person raises the right hand to the side",
    }
    head = [
        {"keyframe": 0, "reasoning": "", "head_pitch": 0, "head_yaw": 0, "head_roll": 0},
        {"keyframe": 10, "reasoning": "look left", "head_pitch": 0, "head_yaw": 60, "head_roll": 0},
    ]
    fingers = [{"frame": [i, i + 1], "reasoning": "", **_fingers(i < 2)} for i in range(3)]
    plan = {  # the composer's plan of the same description (``--llm`` with the composer)
        "steps": [
            {"phrase": "raises the right hand to the side", "kind": "raise", "side": "right", "direction": "side"},
            {"phrase": "gives a thumbs up", "kind": "hand:thumbs_up", "side": "right", "with_previous": True},
            {"phrase": "looks to the left", "kind": "head:look", "direction": "left", "with_previous": True},
        ],
        "not_done": [],
    }

    def script(role, body, n):
        reply = _answer(role, n)
        reply.delay = max(reply.delay, every)
        return reply

    def _answer(role, n):
        if role == "split":
            return Reply("```json\n" + json.dumps(split) + "\n```")
        if role == "head":
            return Reply(json.dumps(head), delay=wait)
        if role == "fingers":
            return Reply(json.dumps(fingers), delay=wait)
        if role == "classify":
            return Reply(json.dumps({"reasoning": "limb motion with a direction", "judge": classify_ok}), delay=wait)
        if role == "judge":
            ok = judge_success[min(n, len(judge_success) - 1)]
            return Reply(
                json.dumps(
                    {
                        "robot_motion": "the green arm is out to the side",
                        "reasoning": "scripted",
                        "success": ok,
                        "suggestion": "raise the green hand higher",
                    }
                )
            )
        if role == "adjust":
            return Reply(_adjust(adjust_cmds))
        if role == "plan":
            return Reply(json.dumps(plan))
        return Reply(status=400)

    return script


def _hand_z(robot, motion, frames):
    pos, _ = robot.motion_frames(motion, [robot.spec.keypoints["right_hand"], robot.spec.keypoints["left_hand"]])
    return pos[frames, 0, 2], pos[frames, 1, 2]


def test_scripted_session_moves_head_fingers_and_raises_the_right_wrist_20cm(robot, raised, tmp_path):
    with ChatServer(script_for([False, True], {1: "move_up"})) as server:
        result = edit_motion(
            raised.motion,
            text=TEXT,
            robot=robot,
            out_dir=tmp_path,
            llm="test-vlm",
            base_url=server.base_url,
            retarget=raised,
            renderer=None,
        )
    motion = result.motion
    sampled = sample_frames(motion.num_frames, 4)
    before, left_before = _hand_z(robot, raised.motion, sampled)
    after, left_after = _hand_z(robot, motion, sampled)
    assert after[1] - before[1] == pytest.approx(0.20, abs=0.03)  # move_up at sampled frame 1
    assert abs(after[0] - before[0]) < 0.01 and abs(after[3] - before[3]) < 0.01  # rest frames untouched
    assert np.all(np.abs(left_after - left_before) < 0.02)  # the other wrist stays
    # head: 60 degrees left at frame 10 (yaw of the head frame in the torso frame)
    _pos, rot = robot.motion_frames(motion, [robot.spec.keypoints["torso"], robot.spec.keypoints["head"]])
    rel = rot[10, 0].T @ rot[10, 1]
    assert np.degrees(np.arctan2(rel[1, 0], rel[0, 0])) == pytest.approx(60.0, abs=2.0)
    # right thumbs up in the first two intervals: four fingers fully bent, thumb straight
    t = sampled[1]
    for finger in ("index", "middle", "ring", "pinky"):
        joint = robot.spec.finger("right", finger)[0].joint
        assert motion.column(joint)[t] == pytest.approx(robot.lower[robot.index(joint)], abs=1e-6)
    assert motion.column(robot.spec.finger("right", "thumb")[0].joint)[t] == pytest.approx(0.0, abs=1e-9)
    # the report and the recordings
    assert set(server.roles()[:2]) == {"split", "classify"} and server.roles()[-1] == "judge"
    assert server.roles().count("judge") == 2 and server.roles().count("adjust") == 1
    rounds = result.report["rounds"]
    assert [r["judge"]["success"] for r in rounds] == [False, True]
    assert rounds[0]["commands"][1]["movement"]["right_wrist"] == "move_up"
    assert rounds[0]["displacement_cm"]["right"][1] == pytest.approx(20.0, abs=3.0)

    def images(role):
        request = next(r for r in server.requests if r["role"] == role)
        parts = request["body"]["messages"][1]["content"]
        return [p["image_url"]["url"] for p in parts if p["type"] == "image_url"]

    assert len(images("fingers")) == 1 and len(images("judge")) == 4  # the grid; the four frames
    assert all(u.startswith("data:image/png;base64,") for u in images("judge"))
    shown = json.loads((tmp_path / "agents" / "judge_round1.json").read_text())["messages"][1]["images"]
    assert shown == [f"edit/round1/frames/frame_0{k}.png" for k in range(4)]
    assert all((tmp_path / p).is_file() for p in shown)
    names = sorted(p.name for p in (tmp_path / "agents").iterdir())
    assert names == [
        "adjust_round1.json",
        "classify.json",
        "fingers.json",
        "head.json",
        "judge_round0.json",
        "judge_round1.json",
        "split.json",
    ]


def test_loop_stops_after_two_adjustments_and_the_key_is_written_nowhere(robot, raised, tmp_path):
    with ChatServer(script_for([False], {1: "move_up", 2: "move_up"})) as server:
        result = edit_motion(
            raised.motion,
            text=TEXT,
            robot=robot,
            out_dir=tmp_path,
            llm="test-vlm",
            base_url=server.base_url,
            retarget=raised,
        )
    assert server.roles().count("judge") == 3 and server.roles().count("adjust") == 2
    assert len(result.report["rounds"]) == 3 and result.report["success"] is False
    assert all(r["headers"]["authorization"] == f"Bearer {KEY}" for r in server.requests)
    (tmp_path / "report.json").write_text(json.dumps(result.report))
    for path in tmp_path.rglob("*"):
        if path.is_file():
            assert KEY not in path.read_text(errors="ignore"), path
    replayed = edit_motion(
        raised.motion,
        text=TEXT,
        robot=robot,
        out_dir=tmp_path / "again",
        llm=f"replay:{tmp_path / 'agents'}",
        retarget=raised,
    )
    assert np.allclose(replayed.motion.joint_pos, result.motion.joint_pos)


def test_classify_no_skips_the_loop_and_independent_requests_overlap(robot, raised, tmp_path):
    with ChatServer(script_for([False], {1: "move_up"}, classify_ok=False, every=0.3)) as server:
        result = edit_motion(
            raised.motion,
            text=TEXT,
            robot=robot,
            out_dir=tmp_path,
            llm="test-vlm",
            base_url=server.base_url,
            retarget=raised,
        )
    assert "judge" not in server.roles() and "adjust" not in server.roles()
    arms = robot.indices([*robot.spec.groups["left_arm"], *robot.spec.groups["right_arm"]])
    # the arms as retargeted, but for the frames where the curled fingers would reach into a thigh
    q = robot.reorder(raised.motion).copy()
    dressed_cols = np.r_[robot.indices(finger_joints(robot)), robot.group_indices("head")]
    q[:, dressed_cols] = robot.reorder(result.motion)[:, dressed_cols]
    curled = with_joints(raised.motion, robot, q)
    expected = clear_curled_hands(raised, raised.motion, curled, robot=robot).body
    assert np.allclose(result.motion.joint_pos[:, arms], expected.joint_pos[:, arms])
    assert result.report["rounds"] == [] and "classify" in result.report["adjust_skipped"]
    assert server.max_in_flight == 2  # classify beside split, then head beside fingers
    assert server.round_trips() == 2


@pytest.mark.slow
@pytest.mark.parametrize(
    ("judges", "adjusts", "trips"), [([False, True], {1: "move_up"}, 4), ([False], {1: "move_up"}, 6)]
)
def test_one_round_costs_four_round_trips_and_two_rounds_six(robot, raised, tmp_path, judges, adjusts, trips):
    with ChatServer(script_for(judges, adjusts, every=0.5)) as server:
        result = edit_motion(
            raised.motion,
            text=TEXT,
            robot=robot,
            out_dir=tmp_path,
            llm="test-vlm",
            base_url=server.base_url,
            retarget=raised,
        )
    assert len(server.requests) == 3 + 2 * len(result.report["rounds"])  # split, classify, head, fingers, judge/adjust
    assert server.round_trips() == trips  # split+classify, head+fingers+judge, then adjust, judge, ...
    first = json.loads((tmp_path / "agents" / "judge_round0.json").read_text())["messages"][1]["images"]
    assert first == [f"edit/start/frames/frame_0{k}.png" for k in range(4)]  # the frames the fingers saw


def test_flexible_primitives_carry_their_own_distance(robot, raised, tmp_path):
    with ChatServer(script_for([False, True], {2: "move_forward:0.12"})) as server:
        result = edit_motion(
            raised.motion,
            text=TEXT,
            robot=robot,
            out_dir=tmp_path,
            llm="test-vlm",
            base_url=server.base_url,
            retarget=raised,
            primitives="flexible",
        )
    system = next(r for r in server.requests if r["role"] == "adjust")["body"]["messages"][0]["content"]
    assert "move_up:D" in system and "metres" in system
    frame = sample_frames(raised.motion.num_frames, 4)[2]
    key = robot.spec.keypoints["right_hand"]
    before = robot.motion_frames(raised.motion, [key])[0][frame, 0]
    after = robot.motion_frames(result.motion, [key])[0][frame, 0]
    assert after[0] - before[0] == pytest.approx(0.12, abs=0.03)  # forward is +x: the robot faces +x
    assert result.report["rounds"][0]["commands"][2]["movement"]["right_wrist"] == "move_forward:0.12"
