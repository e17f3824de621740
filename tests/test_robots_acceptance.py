"""Real motion capture on robots that are not a GR1 keeps its meaning, inside every limit, soles on
the floor (the clip cases of ``benchmarks/robots_acceptance.jsonl``; the benchmark reports them all)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from harmon.evaluate.prompts import load_prompts
from harmon.evaluate.runner import evaluate_motion
from harmon.kinematics import MotionKinematics
from harmon.motion import load_motion
from harmon.retarget import retarget
from harmon.robots import load_robot

from .conftest import REPO

CASES = REPO / "benchmarks" / "robots_acceptance.jsonl"


def _clip_cases(robot) -> list:
    clips = {json.loads(line)["id"] for line in CASES.read_text().splitlines() if '"kind": "clip"' in line}
    return [p for p in load_prompts(CASES, tuple(robot.spec.keypoints)) if p.id in clips]


@pytest.mark.slow
@pytest.mark.parametrize("name", ["gr2t2", "gr3", "g1"])
def test_six_bandai_clips_keep_their_meaning_within_limits_on_the_floor(shared_data, g1_spec, name):
    robot = load_robot(str(g1_spec) if name == "g1" else name)
    failed = []
    for case in _clip_cases(robot):
        clip = sorted(Path(shared_data, "bandai").glob(f"dataset-*_{case.id}_normal_*.bvh"))[0]
        result = retarget(load_motion(clip), robot)
        preds, contract = evaluate_motion(case, result.motion, robot)
        lowest = float(MotionKinematics.of(result.motion, robot).sole_height.min())  # [m]
        error = result.report["keypoint_error"]["mean_cm"]
        if not all(p.passed for p in preds) or contract.checks_failed() or lowest < -0.02 or error > 3.0:
            failed.append((case.id, [p.summary() for p in preds if not p.passed], contract.summary(), lowest, error))
    assert not failed, failed
