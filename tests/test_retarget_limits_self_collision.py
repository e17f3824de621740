"""The self-collision limit: rows match finite differences of the pairs' distances, a step that obeys
them keeps two links from closing in, and retargeted motion capture stays out of self-collision."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from harmon.retarget.retarget import get_retargeter
from tests.ik_cases import ELBOW, bent_elbow, context, directional_derivative


@pytest.fixture(scope="module")
def retargeter(robot):
    return get_retargeter(robot)


def _pair(limit, first: str, second: str) -> int:
    sh = limit.shapes
    for k, (a, b) in enumerate(sh.pairs.tolist()):
        if {sh.shapes[a].link, sh.shapes[b].link} == {first, second}:
            return k
    raise AssertionError(f"no checked pair {first}/{second}")


def test_rows_match_finite_differences_of_the_distances(retargeter):
    limit, kin, model = retargeter.limit("self-collision"), retargeter.kinematics, retargeter.model
    rng = np.random.default_rng(0)
    checked = 0
    for degrees in (60.0, 100.0, 110.0):
        q = bent_elbow(retargeter, degrees)
        q[7:] += rng.normal(scale=0.05, size=model.nq - 7)
        kin.update(q)
        frame = context(retargeter, q)
        rows, _ = limit.linearise(kin, frame)
        direction = rng.normal(size=model.nv)
        numeric = directional_derivative(kin, model, q, lambda frame=frame: limit.values(kin, frame), direction)
        if numeric.shape == (len(rows),):  # the same pairs on both sides of the difference
            assert np.allclose(rows @ direction, numeric, rtol=0.01, atol=1e-4)  # GJK converges to ~1e-6 m
            checked += 1
    assert checked >= 2


def test_a_step_that_closes_the_elbow_further_is_forbidden(retargeter):
    limit, kin, model = retargeter.limit("self-collision"), retargeter.kinematics, retargeter.model
    k = _pair(limit, "right_upper_arm_yaw_link", "right_hand_yaw_link")
    q = bent_elbow(retargeter, 112.0)
    kin.update(q)
    pairs, distances, *_ = limit.contacts(kin, context(retargeter, q))
    d = float(distances[list(pairs).index(k)])
    assert 0.0 < d < 0.01, f"upper arm and forearm {100 * d:.1f} cm apart at 112 deg"
    rows, bound = limit.compute_qp_inequalities(kin, context(retargeter, q))
    row = rows[list(pairs).index(k)]
    flex = np.zeros(model.nv)
    flex[model.joints[model.getJointId(ELBOW)].idx_v] = np.radians(5.0)  # bend 5 deg further
    assert row @ flex > bound[list(pairs).index(k)]  # forbidden
    assert row @ -flex <= bound[list(pairs).index(k)]  # opening the elbow is allowed


def test_distances_carried_over_steps_stay_within_a_millimetre_of_coal(retargeter):
    """The elbow closing 1 deg a frame from 80 to 112 deg, the other joints drifting: where the limit
    moves what coal said along its rows instead of asking again, its bounds stay those of coal's
    distances to ``collision_accuracy`` (1 mm; 0.4 mm here)."""
    limit, kin, model, cfg = (
        retargeter.limit("self-collision"),
        retargeter.kinematics,
        retargeter.model,
        retargeter.config,
    )
    rng = np.random.default_rng(1)
    drift = np.zeros(model.nq - 7)
    scratch: dict = {}
    worst, compared = 0.0, 0
    for degrees in np.arange(80.0, 113.0):
        drift += rng.normal(scale=0.004, size=drift.shape)  # [rad] per frame
        q = bent_elbow(retargeter, degrees)
        q[7:] += drift
        kin.update(q)
        frame = replace(context(retargeter, q), scratch=scratch)  # one solve, a new frame each step
        _, bound = limit.compute_qp_inequalities(kin, frame)
        _, exact, *_ = limit.contacts(kin, frame)
        if len(bound) == len(exact):  # the same pairs within the detection distance
            gap = np.abs(bound / cfg.collision_gain - np.maximum(exact - cfg.collision_distance, 0.0))
            worst, compared = max(worst, float(gap.max(initial=0.0))), compared + 1
    assert compared >= 25
    assert cfg.collision_accuracy == 0.001
    assert worst <= 0.0012, f"carried distances {1000 * worst:.2f} mm off coal's"


def test_the_limit_is_in_the_list_with_its_configured_constants(retargeter):
    limit = retargeter.limit("self-collision")
    cfg = retargeter.config
    assert (limit.safe, limit.detection, limit.gain) == (
        cfg.collision_distance,
        cfg.collision_detection,
        cfg.collision_gain,
    )
    parts = {p for pair in limit.shapes.parts for p in pair.split("/")}
    assert {"left_hand", "right_hand", "head", "torso"} <= parts
    legs = [pair for pair in limit.shapes.parts if set(pair.split("/")) <= {"left_leg", "right_leg", "pelvis"}]
    assert legs and all("pelvis" in pair.split("/") for pair in legs)  # the legs among themselves are left out


def test_a_deep_squat_stops_before_the_thighs_reach_the_pelvis(robot):
    """At the hip's flexion limit (100 degrees) the URDF's thigh geometry is 6 mm into the pelvis's:
    without the pelvis among the limit's parts the squat's bottom has the pelvis in both thighs on 21
    of 91 frames; with it on none, the hips flex to 93 degrees and the squat goes down 29 cm instead of
    32 (the text's predicate asks for more than 12)."""
    from harmon.motion.generators import get_generator
    from harmon.quality import assess
    from harmon.retarget import IkConfig, retarget

    human = get_generator("composer").generate("a person squats down", seed=0).human
    parts = tuple(p for p in IkConfig().collision_parts if p != "pelvis")
    free = retarget(human, robot, config=IkConfig(collision_parts=parts))
    squat = retarget(human, robot)
    before = assess(free.motion, human, robot=robot).metrics["collision"]
    assert before["frames"] >= 10 and any(p.startswith("base_link/") for p in before["pairs"]), before
    after = assess(squat.motion, human, robot=robot).metrics["collision"]
    assert after["frames"] == 0, after
    drop = squat.motion.root_pos[:, 2].min() - squat.motion.root_pos[0, 2]  # [m]
    assert drop < -0.12


def test_a_captured_punch_keeps_its_elbows_out_of_the_upper_arms(shared_data, robot):
    """Without the limit, 217 of the punch's 224 frames have a forearm 5 mm or more into its upper arm."""
    from harmon.motion import load_motion
    from harmon.quality import assess
    from harmon.retarget import IkConfig, retarget

    path = sorted((shared_data / "bandai").glob("dataset-1_punch_normal_*.bvh"))[0]
    human = load_motion(path)
    result = retarget(human, robot)
    quality = assess(result.motion, human, targets=result.targets, robot=robot).metrics
    free = retarget(human, robot, config=IkConfig(self_collision=False))
    before = assess(free.motion, human, targets=free.targets, robot=robot).metrics
    assert before["collision"]["frames"] > 150
    assert quality["collision"]["frames"] <= 5, quality["collision"]
    assert quality["tracking"]["limb_angle_mean_deg"] < before["tracking"]["limb_angle_mean_deg"] + 5.0


def test_a_clap_the_text_asks_for_brings_the_hands_together_and_is_no_collision(robot):
    """Keeping the hands apart would lose the clap (the palms 13 cm apart); the clap's contact cue lets
    the hands meet over the clap, and the collision check does not count their touching."""
    from harmon.motion.generators import get_generator
    from harmon.quality import assess
    from harmon.retarget import retarget

    generated = get_generator("composer").generate("a person claps three times", seed=0)
    assert [c.key for c in generated.cues.contacts] == ["left_hand/right_hand"]
    hands = [robot.spec.keypoints["left_hand"], robot.spec.keypoints["right_hand"]]

    def palms_cm(result) -> float:
        pos, _ = robot.motion_frames(result.motion, hands)
        return float(100 * np.linalg.norm(pos[:, 0] - pos[:, 1], axis=1).min())

    kept_apart = retarget(generated.human, robot)
    clapping = retarget(generated.human, robot, contacts=generated.cues.contacts)
    assert palms_cm(kept_apart) > 8.0
    assert palms_cm(clapping) < 2.0
    quality = assess(clapping.motion, generated.human, robot=robot, touching=clapping.targets.touching).metrics
    assert quality["collision"]["frames"] == 0, quality["collision"]
    counted = assess(clapping.motion, generated.human, robot=robot).metrics
    assert counted["collision"]["frames"] > 5  # the same motion, the clap not known: the hands collide
    assert clapping.report["contacts"][0]["parts"] == ["left_hand", "right_hand"]
