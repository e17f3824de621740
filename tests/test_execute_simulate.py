"""MuJoCo physics check: PD-tracked arms follow the targets; the base follows the plan; contacts."""

from __future__ import annotations

import imageio.v3 as iio
import numpy as np
import pytest

from harmon.execute.plan import plan_execution
from harmon.execute.simulate import SimConfig, simulate_plan
from harmon.robots import load_robot
from tests.robot_motions import straight_walk, wave

ROBOT = load_robot("gr1t1")


def test_waving_arm_tracks_within_5_degrees_rms_and_feet_touch_the_floor():
    plan = plan_execution(wave(seconds=2.0, frequency=1.2), ROBOT)
    result = simulate_plan(plan, ROBOT, video=False)
    assert result.tracking_rms_deg["right_arm"] < 5.0 and result.tracking_rms_deg["left_arm"] < 5.0
    assert result.tracking_rms_deg["right_arm"] > 0.0  # a real simulation lags a little
    assert result.base_error_cm < 2.0
    kinds = {c["kind"] for c in result.contacts}
    assert "foot-floor" in kinds and "self" not in kinds
    elbow = result.motion.column("right_elbow_pitch_joint")
    assert np.ptp(elbow) > np.deg2rad(40)  # the simulated elbow really waved


def test_simulation_video_of_a_walk(tmp_path):
    plan = plan_execution(straight_walk(0.6, seconds=2.0), ROBOT)
    result = simulate_plan(plan, ROBOT, out_dir=tmp_path, config=SimConfig(video_size=128, video_fps=15.0))
    frames = iio.imread(result.video)
    assert frames.shape[1:3] == (128, 128) and len(frames) >= 25
    assert frames.std() > 5.0  # not blank
    travelled = result.motion.root_pos[-1, 0] - result.motion.root_pos[0, 0]
    assert travelled == pytest.approx(plan.root_pos[-1, 0] - plan.root_pos[0, 0], abs=0.03)
