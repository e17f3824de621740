"""The upper body solved again after the dynamics filter: the pelvis the filter shifts and tilts no
longer carries the hands into the thighs, the dynamics it fixed stay fixed, the gesture stays."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.dynamics import filter_result
from harmon.dynamics.filter import filter_motion
from harmon.quality import assess
from harmon.thresholds import threshold


@pytest.fixture(scope="module")
def walk_backward(robot):
    from harmon.motion.generators import get_generator
    from harmon.retarget import retarget

    generated = get_generator("composer").generate("a person walks backward", seed=0)
    result = retarget(generated.human, robot, contacts=generated.cues.contacts)
    return generated.human, result


def _metrics(robot, human, result, motion=None):
    motion = motion if motion is not None else result.motion
    return assess(motion, human, robot=robot, touching=result.targets.touching).metrics


def test_a_filtered_walk_backward_keeps_the_hands_off_the_thighs(robot, walk_backward):
    human, result = walk_backward
    stance = np.stack([result.targets.stance["left"], result.targets.stance["right"]], axis=1)
    riding = filter_motion(result.motion, robot, stance).motion  # the arms' joints as they were
    filtered = filter_result(result, robot)
    assert _metrics(robot, human, result)["collision"]["frames"] == 0  # as retargeted, no collision
    assert _metrics(robot, human, result, riding)["collision"]["frames"] > 20  # the hands ride into the thighs
    after = _metrics(robot, human, filtered)
    assert after["collision"]["frames"] == 0, after["collision"]
    assert after["dynamics"]["external_force_mean_pct"] <= threshold("dynamics.external_force_mean_pct").value
    assert after["dynamics"]["zmp_outside_share"] <= threshold("dynamics.zmp_outside_share").value
    assert filtered.report["dynamics"]["upper_body_frames"] == result.motion.num_frames


def test_the_hands_keep_their_place_beside_the_body(robot, walk_backward):
    """The wrists' targets moved with the pelvis: the re-solved arms follow them within 0.25 cm of how
    closely the IK followed the human's (0.7 cm), closer than arms riding on the tilted pelvis (1.0 cm)."""
    from harmon.retarget.editing import reduced_q
    from harmon.retarget.retarget import frame_positions, get_retargeter, keypoint_errors

    _, result = walk_backward
    stance = np.stack([result.targets.stance["left"], result.targets.stance["right"]], axis=1)
    filtered = filter_result(result, robot)
    ik = get_retargeter(robot, result.config)
    riding = ik.placements(reduced_q(robot, ik, filter_motion(result.motion, robot, stance).motion))
    ridden = keypoint_errors(frame_positions(ik, riding.positions, list(ik.config.position_costs)), filtered.targets)
    for arm in ("left_arm", "right_arm"):
        before = result.report["keypoint_error"]["groups"][arm]["mean_cm"]
        after = filtered.report["keypoint_error"]["groups"][arm]["mean_cm"]
        assert after < before + 0.25
        assert after < ridden["groups"][arm]["mean_cm"] - 0.1


def test_frames_the_filter_leaves_alone_keep_their_upper_body(robot):
    from tests.quality_motions import standing

    result, _ = standing()
    filtered = filter_result(result, robot)
    assert filtered.report["dynamics"]["upper_body_frames"] == 0  # standing: the pelvis and legs stay
    upper = robot.indices([j for g in ("waist", "head", "left_arm", "right_arm") for j in robot.spec.groups[g]])
    assert np.abs(filtered.motion.joint_pos[:, upper] - result.motion.joint_pos[:, upper]).max() < 1e-12
