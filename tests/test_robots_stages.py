"""Every stage on every robot: generate (retarget + edit), render, execute, evaluate, on the Fourier
robots that are not a GR1 and on the Unitree G1 from ``harmon robot init`` (no head, three fingers)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from harmon.cli import main
from harmon.evaluate.contract import check_contract
from harmon.io.motion_file import load_robot_motion
from harmon.kinematics import MotionKinematics
from harmon.robots import load_robot
from harmon.robots.saved import open_motion

TEXT = "a person waves with the right hand, nods and makes a fist with the left hand"


@pytest.fixture(scope="module")
def g1_specs(g1_spec) -> dict[str, Path]:
    """The G1 spec as init writes it, and a copy beside it whose waist carries head cues."""
    waist = g1_spec.parent / "waist.toml"
    text = (
        g1_spec.read_text()
        .replace('head_cues = "none"', 'head_cues = "waist"')
        .replace('name = "g1"', 'name = "g1_waist"')
    )
    waist.write_text(text)
    return {"g1": g1_spec, "g1_waist": waist}


@pytest.fixture(scope="module")
def generated(tmp_path_factory, g1_specs):
    """One short generate run per robot (no render), by robot label."""
    runs = {}
    for label in ("gr2t2", "gr3", "qinglong", "g1", "g1_waist"):
        robot = str(g1_specs[label]) if label in g1_specs else label
        out = tmp_path_factory.mktemp(label) / "run"
        code = main(["generate", TEXT, "--robot", robot, "--out", str(out), "--no-render", "--duration", "4"])
        assert code == 0
        runs[label] = out
    return runs


@pytest.mark.slow
@pytest.mark.parametrize("label", ["gr2t2", "gr3", "qinglong", "g1"])
def test_generate_meets_the_contract_and_does_what_the_words_say(generated, label):
    saved = open_motion(generated[label])  # a user's robot: the spec file motion.npz records
    motion, robot = saved.motion, saved.robot
    assert motion.robot == ("g1" if label == "g1" else label)
    assert motion.joint_names == robot.joint_names  # every movable joint of that robot's URDF
    kin = MotionKinematics.of(motion, robot)
    assert check_contract(motion, robot, kin).passed
    body = kin.body_pos
    right, shoulder = body[:, kin.index("right_hand")], body[:, kin.index("right_shoulder")]
    up = right[:, 2] > shoulder[:, 2]
    assert up.mean() > 0.2 and np.ptp(right[up, 1]) > 0.1  # the right hand waves above its shoulder
    index = robot.spec.finger("left", "index")[0]
    assert index.fraction(motion.column(index.joint)).max() > 0.6  # the left fist closes


@pytest.mark.slow
def test_head_cues_are_reported_not_possible_on_a_headless_robot_or_carried_by_its_waist(generated):
    plain = json.loads((generated["g1"] / "report.json").read_text())["edit"]
    assert plain["head"]["status"] == "not possible on this robot"
    assert "ring" in plain["fingers"]["note"] and "left_ring" in plain["fingers"]["skipped"]
    waist = json.loads((generated["g1_waist"] / "report.json").read_text())["edit"]
    assert waist["head"]["carried_by"] == "waist"
    nodding = load_robot_motion(generated["g1_waist"])
    still = load_robot_motion(generated["g1"])
    pitch = nodding.column("waist_pitch_joint") - still.column("waist_pitch_joint")
    assert np.ptp(pitch) > np.radians(10)  # the nod bends the torso instead
    gr3 = json.loads((generated["gr3"] / "report.json").read_text())["edit"]
    assert gr3["head"]["carried_by"] == "head" and "roll" not in gr3["head"].get("not_possible", {})


@pytest.mark.slow
def test_render_colours_the_arms_from_the_specs_groups_and_execute_runs(generated, tmp_path, capsys):
    run = generated["g1"]
    assert main(["render", str(run), "--out", str(tmp_path / "r"), "--no-video", "--frames", "1", "--size", "160"]) == 0
    image = np.asarray(Image.open(tmp_path / "r" / "frames" / "frame_00.png").convert("RGB")).astype(int)
    red = (image[..., 0] > 150) & (image[..., 1] < 90) & (image[..., 2] < 90)
    green = (image[..., 1] > 120) & (image[..., 0] < 90) & (image[..., 2] < 110)
    cols = np.arange(image.shape[1])
    assert red.sum() > 20 and green.sum() > 20
    assert cols[red.any(axis=0)].mean() > cols[green.any(axis=0)].mean()  # the left arm on the image's right
    assert main(["execute", str(run), "--out", str(tmp_path / "x")]) == 0
    report = json.loads((tmp_path / "x" / "execute" / "report.json").read_text())
    assert report["robot"] == "g1" and report["safety"]["exported_violations"] == []
    assert main(["execute", str(run), "--out", str(tmp_path / "y"), "--robot-backend", "grx"]) == 2
    assert "only the Fourier GR1" in capsys.readouterr().err
    assert not (tmp_path / "y").exists()


@pytest.mark.slow
def test_simulation_tracks_the_g1s_upper_body(generated, g1_specs, tmp_path):
    from harmon.execute.plan import plan_execution
    from harmon.execute.simulate import SimConfig, simulate_plan

    motion = load_robot_motion(generated["g1"])
    robot = load_robot(str(g1_specs["g1"]))
    plan = plan_execution(motion, robot)
    result = simulate_plan(plan, robot, config=SimConfig(video_size=96), video=False)
    assert set(result.tracking_rms_deg) == {"waist", "left_arm", "right_arm", "left_hand", "right_hand", "legs"}
    assert result.tracking_rms_deg["right_arm"] < 5.0 and result.base_error_cm < 2.0


@pytest.mark.slow
def test_eval_runs_on_a_users_robot_spec(g1_spec, tmp_path, capsys):
    prompts = tmp_path / "prompts.jsonl"
    lines = [
        {
            "id": "up",
            "text": "a person raises the left hand above the head",
            "preds": [{"type": "holds", "lhs": "pos.left_hand.z", "op": ">", "rhs": "pos.head.z", "for": 0.5}],
        },
        {
            "id": "fist",
            "text": "a person makes a fist with the right hand",
            "preds": [{"type": "holds", "lhs": "curl.right_index", "op": ">", "rhs": 0.6, "for": 0.5}],
        },
    ]
    prompts.write_text("\n".join(json.dumps(line) for line in lines) + "\n")
    assert main(["eval", str(prompts), "--robot", str(g1_spec), "--out", str(tmp_path / "eval")]) == 0
    summary = json.loads((tmp_path / "eval" / "results.json").read_text())["summary"]
    assert summary["passed"] == 2 and summary["contract_passed"] == 2
