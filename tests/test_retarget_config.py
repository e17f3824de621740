"""Every retargeting constant is a field of ``IkConfig``: recorded in the report, read back from it,
and each rule that builds the targets follows its field."""

from __future__ import annotations

import json

import numpy as np
import pytest

from harmon.errors import UnknownNameError
from harmon.retarget import IkConfig, retarget
from harmon.retarget.shape_fit import fit_segments
from harmon.retarget.targets import build_targets
from harmon.skeleton import INDEX
from tests.edit_humans import UPPER, standing_pose
from tests.test_retarget_ik import _standing_human


def test_the_report_records_the_config_and_it_reads_back_from_json(robot):
    config = IkConfig(max_iterations=2, lift_window=0.3, convergence_tasks=("pelvis", "r_wrist"))
    result = retarget(_standing_human(robot, frames=10), robot, config=config)
    recorded = json.loads(json.dumps(result.report["ik_config"]))
    assert recorded["lift_window"] == 0.3 and recorded["stance_speed"] == 0.3
    assert IkConfig.from_dict(recorded) == config
    assert result.config == config


def test_an_unknown_field_is_refused_with_the_valid_ones():
    with pytest.raises(UnknownNameError) as info:
        IkConfig.from_dict({"stance_sped": 0.3})
    assert "stance_speed" in info.value.valid


@pytest.fixture(scope="module")
def walk(robot):
    from harmon.motion.generators import get_generator

    return fit_segments(get_generator("composer").generate("a person walks forward", seed=0).human, robot).human


def test_contact_detection_follows_the_stance_speed(robot, walk):
    default = build_targets(walk, robot).stance["left"].mean()
    strict = build_targets(walk, robot, IkConfig(stance_speed=0.05)).stance["left"].mean()
    assert strict < default - 0.05, f"contact share {100 * strict:.0f} % for {100 * default:.0f} %"


def test_a_swinging_sole_keeps_the_configured_clearance(robot, walk):
    for clearance in (0.02, 0.05):
        targets = build_targets(walk, robot, IkConfig(swing_clearance=clearance))
        swinging = ~targets.stance["left"]
        assert swinging.any()
        assert targets.clearance["left"][swinging].max() == pytest.approx(clearance, abs=1e-6)


def test_raised_arms_are_lifted_only_while_arm_lift_is_on(robot):
    """A human head sits about 10 cm above the shoulders, the GR1's 23 cm: a hand raised well above a
    human head is lifted so that it stays as far above the robot's."""
    joints = standing_pose(robot)
    sh = joints[INDEX["r_shoulder"]].copy()
    joints[INDEX["head"], 2] = sh[2] + 0.10
    joints[INDEX["neck"], 2] = sh[2] + 0.05
    joints[INDEX["r_elbow"]] = sh + [0.0, -UPPER * 0.7, UPPER * 0.7]  # the arm up and out at 45 degrees
    joints[INDEX["r_wrist"]] = sh + [0.0, -0.49 * 0.7, 0.49 * 0.7]
    human = _standing_human(robot, frames=5)
    from dataclasses import replace

    human = replace(human, joints=np.repeat(joints[None], 5, axis=0))
    lifted = fit_segments(human, robot).human.joints[0, INDEX["r_wrist"], 2]
    kept = fit_segments(human, robot, IkConfig(arm_lift=False)).human.joints[0, INDEX["r_wrist"], 2]
    assert 100 * (lifted - kept) > 3.0, f"the lift raised the wrist {100 * (lifted - kept):.1f} cm"
