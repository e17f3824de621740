"""The robot's T pose, solved on its own arms: elbow and wrist straight out to the side, level.

For each arm the targets are on the horizontal line from the shoulder centre toward the arm's side
(+y for the left), the elbow at its distance from the shoulder centre and the wrist one forearm
further. The arm joints within their limits are found by bounded least squares (a small pull
toward zero keeps the redundant joints, the shoulder yaw and the wrist, near their zero),
started with the abduction joint a quarter turn either way; the better start wins.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from scipy.optimize import least_squares

from harmon.robots.infer.body import Limb
from harmon.robots.infer.kinematics import Kinematics

REGULARISATION = 0.02  # [m/rad] pull of each joint toward zero


def _points(kin: Kinematics, angles: dict[str, float], limb: Limb, elbow_link: str) -> tuple[np.ndarray, ...]:
    data = kin.placements(kin.configuration(angles))
    return tuple(kin.frame_pos(f, data) for f in (limb.shoulder_center, elbow_link, limb.wrist))


def _fast_fk(kin: Kinematics, joints: tuple[str, ...], frames: tuple[str, ...]):
    """A function of the joints' angles (J,) giving the frames' positions (F, 3), one Data reused."""
    model = kin.model
    data = model.createData()
    q0 = kin.configuration()
    cols = [model.joints[model.getJointId(j)].idx_q for j in joints]
    ids = [model.getFrameId(f) for f in frames]

    def fk(x: np.ndarray) -> np.ndarray:
        q = q0.copy()
        q[cols] = x
        pin.forwardKinematics(model, data, q)
        return np.array([pin.updateFramePlacement(model, data, i).translation for i in ids])

    return fk


def solve_arm(kin: Kinematics, limb: Limb, side: float) -> tuple[dict[str, float], float]:
    """(joint -> [rad] for the arm's T pose, residual [m]) for the arm on ``side`` (+1 left)."""
    joints = limb.arm
    abduct = joints.index(kin.tree.parent_joint[limb.shoulder_center])
    lo, hi = np.array([kin.limits(j)[0] for j in joints]), np.array([kin.limits(j)[1] for j in joints])
    starts = []
    for turn in (-np.pi / 2, np.pi / 2):  # the abduction joint a quarter turn either way
        x = np.clip(np.zeros(len(joints)), lo, hi)
        x[abduct] = np.clip(turn, lo[abduct], hi[abduct])
        starts.append(x)
    return solve_arm_along(kin, limb, np.array([0.0, side, 0.0]), starts)


def solve_arm_along(
    kin: Kinematics,
    limb: Limb,
    direction: np.ndarray,
    starts: list[np.ndarray],
    forearm: np.ndarray | None = None,
    around: np.ndarray | None = None,
) -> tuple[dict[str, float], float]:
    """(joint -> [rad], residual [m]): the upper arm along the unit ``direction`` (3,) from its
    shoulder centre and the forearm along ``forearm`` (default: the same, a straight arm), solved
    from each of ``starts`` (arm joint angles (J,) [rad]); the best fit wins. The redundant joints
    are pulled toward ``around`` (J,) [rad] (default zero)."""
    elbow_link = kin.tree.joint_child[limb.elbow]
    shoulder, elbow, wrist = _points(kin, {}, limb, elbow_link)
    upper, fore = float(np.linalg.norm(elbow - shoulder)), float(np.linalg.norm(wrist - elbow))
    target_elbow = shoulder + upper * direction
    target_wrist = target_elbow + fore * (direction if forearm is None else forearm)
    joints = limb.arm
    lo = np.array([kin.limits(j)[0] for j in joints])
    hi = np.array([kin.limits(j)[1] for j in joints])

    fk = _fast_fk(kin, joints, (elbow_link, limb.wrist))

    def residual(x: np.ndarray) -> np.ndarray:
        e, w = fk(x)
        return np.concatenate([e - target_elbow, w - target_wrist, REGULARISATION * (x - rest)])

    rest = np.zeros(len(joints)) if around is None else around
    fits = [least_squares(residual, np.clip(x0, lo, hi), bounds=(lo, hi), max_nfev=60 * len(joints)) for x0 in starts]
    best = min(fits, key=lambda r: r.cost)
    angles = {j: round(float(v), 4) for j, v in zip(joints, best.x, strict=True) if abs(v) > 1e-3}
    _, e, w = _points(kin, angles, limb, elbow_link)
    error = max(float(np.linalg.norm(e - target_elbow)), float(np.linalg.norm(w - target_wrist)))
    return angles, error


def arm_reach(kin: Kinematics, limb: Limb, shoulder_keypoint: str, t_pose: dict[str, float]) -> float:
    """[m] shoulder keypoint to hand keypoint with the arm straight (at the T pose)."""
    data = kin.placements(kin.configuration(t_pose))
    return float(np.linalg.norm(kin.frame_pos(limb.hand_link, data) - kin.frame_pos(shoulder_keypoint, data)))
