"""How closely the robot follows the human: keypoint errors and limb directions.

Keypoint errors compare the robot's retargeting frames with the IK targets (the human fitted to the
robot's size): globally, and relative to the pelvis (PHC's local error). Without the targets they
are rebuilt from the human motion exactly as retargeting builds them, then moved rigidly so that
frame 0's pelvis target lies on the robot's pelvis and faces its heading. Limb directions compare
the unit vectors of the upper arms, forearms, thighs and shanks with the human's (no fitting
involved), after the same rigid turn.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from harmon.geometry import angle_between, matrix_heading, quat_heading, rot_z
from harmon.quality.sample import MotionSample
from harmon.retarget.targets import IkTargets, build_targets, frame_from_axes
from harmon.skeleton import INDEX

LIMBS: tuple[tuple[str, str], ...] = (
    ("l_shoulder", "l_elbow"),
    ("l_elbow", "l_wrist"),
    ("r_shoulder", "r_elbow"),
    ("r_elbow", "r_wrist"),
    ("l_hip", "l_knee"),
    ("l_knee", "l_ankle"),
    ("r_hip", "r_knee"),
    ("r_knee", "r_ankle"),
)


@dataclass(frozen=True)
class TrackingQuality:
    keypoint_mean_cm: float  # [cm] global keypoint error
    keypoint_max_cm: float
    local_mean_cm: float  # [cm] keypoint error with both pelvises at the origin
    local_max_cm: float
    limb_angle_mean_deg: float  # [deg] angle between robot and human limb directions
    limb_angle_max_deg: float
    limb_angle_p95_deg: float

    def as_dict(self) -> dict:
        return asdict(self)


def _human_heading(joints: np.ndarray) -> float:
    """[rad] heading of the human pelvis (hips and spine) at frame 0 of ``joints`` (T, 22, 3)."""
    j = joints[0]
    left = j[INDEX["l_hip"]] - j[INDEX["r_hip"]]
    up = j[INDEX["spine3"]] - j[INDEX["pelvis"]]
    return float(matrix_heading(frame_from_axes(left[None], up[None])[0]))


def _turn(sample: MotionSample, heading: float) -> np.ndarray:
    """(3, 3) rotation about z taking a frame at ``heading`` to the robot's frame-0 heading."""
    return rot_z(float(quat_heading(sample.motion.root_quat[0])) - heading)


def fitted_targets(sample: MotionSample) -> IkTargets:
    """The IK targets of the sample's human, rebuilt as retargeting builds them, on the robot's frame 0."""
    from harmon.retarget.shape_fit import fit_segments

    assert sample.human is not None
    targets = build_targets(fit_segments(sample.human, sample.robot).human, sample.robot)
    pelvis = targets.positions["pelvis"]
    turn = _turn(sample, float(matrix_heading(targets.rotations["pelvis"][0])))
    shift = sample.motion.root_pos[0] - pelvis[0] @ turn.T
    shift[2] = 0.0
    return IkTargets(
        fps=targets.fps,
        positions={k: v @ turn.T + shift for k, v in targets.positions.items()},
        rotations={k: np.einsum("ij,tjk->tik", turn, v) for k, v in targets.rotations.items()},
        stance=targets.stance,
    )


def limb_angles(sample: MotionSample) -> np.ndarray:
    """(T, 8) [deg] angle between each robot limb and the same limb of the human."""
    assert sample.human is not None
    joints = sample.human.joints
    turn = _turn(sample, _human_heading(joints))
    out = np.empty((sample.num_frames, len(LIMBS)))
    for k, (a, b) in enumerate(LIMBS):
        robot = sample.position(b) - sample.position(a)
        human = (joints[:, INDEX[b]] - joints[:, INDEX[a]]) @ turn.T
        out[:, k] = np.degrees(angle_between(robot, human))
    return out


def tracking_quality(sample: MotionSample, targets: IkTargets | None = None) -> TrackingQuality | None:
    """None when the sample has no human (an imported motion without ``human_motion.npy``)."""
    if sample.human is None:
        return None
    if sample.human.num_frames != sample.num_frames:
        return None
    targets = targets or fitted_targets(sample)
    names = [n for n in targets.positions if n in sample.names]
    robot = np.stack([sample.position(n) for n in names], axis=1)  # (T, K, 3)
    target = np.stack([targets.positions[n] for n in names], axis=1)
    err = 100 * np.linalg.norm(robot - target, axis=-1)
    pelvis = names.index("pelvis")
    local = 100 * np.linalg.norm(
        (robot - robot[:, pelvis : pelvis + 1]) - (target - target[:, pelvis : pelvis + 1]), axis=-1
    )
    local = np.delete(local, pelvis, axis=1)
    angles = limb_angles(sample)
    return TrackingQuality(
        keypoint_mean_cm=float(err.mean()),
        keypoint_max_cm=float(err.max()),
        local_mean_cm=float(local.mean()),
        local_max_cm=float(local.max()),
        limb_angle_mean_deg=float(angles.mean()),
        limb_angle_max_deg=float(angles.max()),
        limb_angle_p95_deg=float(np.percentile(angles, 95)),
    )


__all__ = ["LIMBS", "TrackingQuality", "fitted_targets", "limb_angles", "tracking_quality"]
