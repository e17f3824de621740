"""The robot on its own feet in MuJoCo under the whole-body controller: standing, pushed, asked the
impossible, standing on one leg, walking; and what ``execute --sim`` writes."""

from __future__ import annotations

import json

import numpy as np
import pytest

from harmon.cli import main
from harmon.evaluate.contract import check_contract
from harmon.execute import execute_motion
from harmon.execute.physics import PhysicsConfig, Push, simulate_physics
from harmon.execute.plan import plan_execution
from harmon.io.motion_file import load_robot_motion, save_robot_motion
from harmon.pipeline import generate
from harmon.robots import load_robot
from harmon.types import RobotMotion
from tests.robot_motions import forward_lean, make_motion, one_leg, standing_joints, straight_walk, wave

GR1 = load_robot("gr1t1")
WEIGHT = 53.71 * 9.81  # [N]


def _standing(seconds: float) -> RobotMotion:
    return make_motion(standing_joints(int(30 * seconds)))


def test_standing_still_10_s_stays_up_with_the_pelvis_within_1_cm():
    plan = plan_execution(_standing(10.0), GR1)
    result = simulate_physics(plan, GR1)
    report = result.report
    assert report["outcome"] == "stood" and not report["fell"]
    drift = np.linalg.norm(result.motion.root_pos - plan.root_pos[: result.motion.num_frames], axis=1)
    assert drift.max() < 0.01  # [m]
    assert report["duration_s"] == pytest.approx(10.0, abs=0.05) and report["foot_slip_cm"] < 1.0


def test_a_motion_starting_with_a_heel_up_starts_on_both_feet_flat_and_stands():
    joints = standing_joints(60)
    joints[:10, GR1.index("left_ankle_pitch_joint")] -= 0.5  # [rad] the clip starts mid-stride
    result = simulate_physics(plan_execution(make_motion(joints), GR1), GR1)
    assert not result.report["fell"], result.report["outcome"]
    _, rotations = GR1.motion_frames(result.motion, list(GR1.spec.foot_frames))
    tilt = np.degrees(np.arccos(np.clip(rotations[0, :, 2, 2], -1.0, 1.0)))  # (2,) [deg] at the start
    assert tilt.max() < 2.0


def test_a_two_second_sideways_push_of_a_tenth_of_the_weight_is_survived():
    push = Push(start_s=0.5, duration_s=2.0, force=(0.0, 0.1 * WEIGHT, 0.0))
    result = simulate_physics(plan_execution(_standing(3.5), GR1), GR1, config=PhysicsConfig(pushes=(push,)))
    assert not result.report["fell"], result.report["outcome"]
    sway = result.motion.root_pos[:, 1]
    assert 0.003 < sway.max() < 0.08  # [m] it gave way a little, toward the push


def test_a_statically_impossible_lean_is_a_fall_or_a_departure_never_stood():
    report = simulate_physics(plan_execution(forward_lean(30.0, seconds=2.0), GR1), GR1).report
    assert report["outcome"] != "stood"
    assert report["fell"] or report["outcome"].startswith("departed from the motion")


def test_a_one_leg_stand_the_gr1t1_hip_cannot_hold_keeps_the_foot_down_and_says_why():
    report = simulate_physics(plan_execution(one_leg(seconds=4.5), GR1), GR1).report
    assert not report["fell"]
    refused = report["departure"]["liftoffs_refused"]
    assert refused and refused[0]["joint"] == "right_hip_roll_joint" and refused[0]["ratio"] > 1.0
    assert "kept the left foot down" in report["outcome"]


@pytest.mark.slow
def test_the_gr1t2_stands_on_one_leg_with_its_centre_of_mass_moved_over_the_standing_sole():
    robot = load_robot("gr1t2")
    result = simulate_physics(plan_execution(one_leg(robot="gr1t2"), robot), robot)
    assert not result.report["fell"], result.report["outcome"]
    assert result.report["departure"]["com_max_cm"] > 8  # the motion kept its pelvis centred; the robot could not
    left = result.motion.root_pos  # the left foot really left the floor
    feet, _ = robot.motion_frames(result.motion, list(robot.spec.foot_frames))
    assert feet[:, 0, 2].max() - feet[0, 0, 2] > 0.1 and left.shape[0] > 100


@pytest.mark.slow
def test_the_gr1t2_walks_two_metres_from_the_locomotion_commands_within_20_cm():
    source = straight_walk(0.4, seconds=5.0)
    robot = load_robot("gr1t2")
    motion = RobotMotion("gr1t2", source.fps, source.joint_names, source.joint_pos, source.root_pos, source.root_quat)
    report = simulate_physics(plan_execution(motion, robot), robot).report
    assert not report["fell"] and report["steps"] >= 6
    assert report["walked_m"] > 1.5 and report["path_error_cm"]["final"] < 20


def _generated_sim(text: str, robot, folder) -> dict:
    """``report.json`` -> ``sim`` of ``text`` generated (no rendering) and executed with ``--sim``."""
    run = generate(text, folder, robot=robot, render=False)
    return execute_motion(run.motion, folder, robot=robot, sim=True, video=False).report["sim"]


@pytest.mark.slow
@pytest.mark.parametrize("text", ["a person jumps", "a person kicks with the left leg"])
def test_a_generated_jump_or_kick_stays_up_on_the_gr1t1_and_says_how_it_departed(tmp_path, text):
    sim = _generated_sim(text, GR1, tmp_path)
    assert not sim["fell"], sim["outcome"]
    assert "departed from the motion" in sim["outcome"]  # no flight, no one-leg kick on its hips


@pytest.mark.slow
@pytest.mark.parametrize("seed", [1, 2, 3])
def test_a_generated_jump_stays_up_with_every_reference_joint_off_by_a_third_of_a_degree(tmp_path, seed):
    """A change of the reference as small as a retargeting change does not decide a fall (with the
    centre of mass weighed 100 and the standing posture 0.05 these three fell)."""
    motion = generate("a person jumps", tmp_path, robot=GR1, render=False).motion
    offset = np.radians(0.3) * np.random.default_rng(seed).standard_normal(motion.joint_pos.shape[1])
    moved = RobotMotion(
        "gr1t1", motion.fps, motion.joint_names, motion.joint_pos + offset, motion.root_pos, motion.root_quat
    )
    report = simulate_physics(plan_execution(moved, GR1), GR1).report
    assert not report["fell"], report["outcome"]


@pytest.mark.slow
def test_the_gr1t1_waves_while_walking_forward_and_ends_within_20_cm_of_its_path(tmp_path):
    sim = _generated_sim("a person waves with the right hand while walking forward", GR1, tmp_path)
    assert not sim["fell"], sim["outcome"]
    assert sim["walked_m"] > 1.5 and sim["path_error_cm"]["final"] < 20
    assert sim["upper_body_rms_deg"]["right_arm"] < 5.0  # the wave lags the walk's balance a little


@pytest.mark.slow
def test_the_g1_from_robot_init_walks_forward_with_its_feet_as_it_stands(tmp_path, g1_spec):
    robot = load_robot(str(g1_spec))
    run = generate("a person walks forward", tmp_path, robot=robot, render=False)
    result = execute_motion(run.motion, tmp_path, robot=robot, sim=True, video=False)
    sim = result.report["sim"]
    assert not sim["fell"], sim["outcome"]
    assert sim["walked_m"] > 1.5 and sim["path_error_cm"]["final"] < 20
    motion = load_robot_motion(result.files["sim_motion"])
    feet, _ = robot.motion_frames(motion, list(robot.spec.foot_frames))
    apart = np.abs(feet[:, 0, 1] - feet[:, 1, 1])  # (N,) [m] across the walk (along x)
    assert apart.max() < 0.2  # it stands 0.13 m apart; with every joint at zero, 0.24 m


def test_execute_sim_writes_a_simulated_motion_that_meets_the_output_contract(tmp_path):
    result = execute_motion(wave(seconds=2.0), tmp_path, robot=GR1, sim=True, video=False)
    report = json.loads(result.files["report"].read_text())
    sim = report["sim"]
    assert sim["base"] == "free" and sim["outcome"] == "stood" and sim["motion"] == "sim/motion.npz"
    assert sim["upper_body_rms_deg"]["right_arm"] < 3.0 and set(sim["torque_ratio_max"]) >= {"legs", "right_arm"}
    assert max(sim["torque_ratio_max"].values()) <= 1.0 + 1e-6  # torques inside the URDF efforts
    motion = load_robot_motion(result.files["sim_motion"])
    assert motion.fps == 30.0 and check_contract(motion, GR1).passed, check_contract(motion, GR1).summary()
    assert "simulation" not in report  # the kinematic playback's section


def test_sim_base_welded_is_the_kinematic_playback_and_a_bad_base_ends_in_one_line(tmp_path, capsys):
    save_robot_motion(wave(seconds=1.0), tmp_path / "motion.npz")
    code = main(["execute", str(tmp_path), "--out", str(tmp_path), "--sim", "--sim-base", "welded", "--no-video"])
    out = capsys.readouterr().out
    assert code == 0 and "simulation (welded base): kinematic playback" in out
    report = json.loads((tmp_path / "execute" / "report.json").read_text())
    assert report["sim"]["base"] == "welded" and report["simulation"]["base_error_cm"] < 2.0
    code = main(["execute", str(tmp_path), "--out", str(tmp_path / "b"), "--sim", "--sim-base", "floating"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "floating" in err[0] and "free" in err[0]
