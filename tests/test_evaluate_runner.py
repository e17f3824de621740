"""Evaluating prompts on robot motions, and ``run_eval`` end to end through the pipeline."""

from __future__ import annotations

import json

import numpy as np

from harmon.evaluate.prompts import load_prompts
from harmon.evaluate.runner import EvalOptions, evaluate_motion, run_eval
from harmon.robots import load_robot

FPS = 30.0
STAND_Z = 0.9231  # [m] pelvis height with the soles on the floor


def raise_right_arm(frames: int = 60):
    """The GR1 lifting its right arm overhead in 1 s and holding it for 1 s."""
    robot = load_robot("gr1t1")
    q = np.zeros((frames, len(robot.joint_names)))
    ramp = np.clip(np.arange(frames) / 30.0, 0.0, 1.0)
    q[:, robot.index("right_shoulder_pitch_joint")] = -2.7 * (3 * ramp**2 - 2 * ramp**3)
    pos = np.tile([0.0, 0.0, STAND_Z], (frames, 1))
    return robot.make_motion(FPS, q, pos, np.tile([1.0, 0.0, 0.0, 0.0], (frames, 1)))


def prompts_file(tmp_path, *rows):
    path = tmp_path / "prompts.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in rows))
    return path


RIGHT_UP = {
    "id": "up",
    "text": "a person raises the right hand above the head",
    "preds": [
        {"type": "holds", "lhs": "pos.right_hand.z", "op": ">", "rhs": "pos.head.z", "for": 0.5},
        {
            "type": "not",
            "pred": {"type": "holds", "lhs": "pos.left_hand.z", "op": ">", "rhs": "pos.head.z", "for": 0.3},
        },
    ],
}
LEFT_UP = {
    "id": "left",
    "text": "a person stands still",
    "preds": [  # a prompt a still robot fails
        {"type": "holds", "lhs": "pos.left_hand.z", "op": ">", "rhs": "pos.head.z", "for": 0.5},
    ],
}


def test_a_right_arm_raise_passes_the_right_prompt_and_fails_the_left(tmp_path):
    up, left = load_prompts(
        prompts_file(tmp_path, RIGHT_UP, LEFT_UP),
        (
            "pelvis",
            "torso",
            "head",
            "left_hand",
            "right_hand",
            "left_shoulder",
            "right_shoulder",
            "left_elbow",
            "right_elbow",
            "left_foot",
            "right_foot",
        ),
    )
    motion = raise_right_arm()
    preds, contract = evaluate_motion(up, motion, load_robot("gr1t1"))
    assert [p.passed for p in preds] == [True, True] and contract.passed, contract.summary()
    assert preds[0].measured > 0.8  # seconds with the hand over the head
    [fail], _ = evaluate_motion(left, motion, load_robot("gr1t1"))
    assert not fail.passed and fail.measured == 0.0


def test_run_eval_writes_a_folder_per_prompt_and_results(tmp_path):
    path = prompts_file(tmp_path, RIGHT_UP, LEFT_UP)
    out = tmp_path / "eval"
    seen = []
    run = run_eval(
        path,
        out,
        EvalOptions(duration=3.0),
        robot=load_robot("gr1t1"),
        on_result=lambda r, done, total: seen.append((r.id, done, total)),
    )
    assert [s[1:] for s in seen] == [(1, 2), (2, 2)]
    assert (out / "up" / "motion.npz").is_file() and (out / "left" / "motion.npz").is_file()
    data = json.loads((out / "results.json").read_text())
    assert data["summary"]["total"] == 2 and data["summary"]["passed"] == run.passed
    by_id = {p["id"]: p for p in data["prompts"]}
    assert by_id["up"]["passed"], by_id["up"]
    assert not by_id["left"]["predicates_passed"]
    assert by_id["left"]["predicates"][0]["measured"] < 0.5
    assert by_id["up"]["predicates"][0]["pred"] == RIGHT_UP["preds"][0]
