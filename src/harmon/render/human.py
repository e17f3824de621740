"""The human motion drawn as a capsule figure beside the robot, to debug retargeting.

The figure stands ``HUMAN_OFFSET`` to the robot's left on the image: to the robot's right in the
front view, in front of it in the side view. Its left limbs are light red and its right limbs light
green, like the robot's arms.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from harmon.errors import InputError
from harmon.skeleton import JOINT_NAMES, NUM_JOINTS, PARENTS
from harmon.types import HumanMotion

HUMAN_OFFSET = 1.0  # [m] sideways from the robot on the image
BONE_RADIUS = 0.035  # [m]
HEAD_RADIUS = 0.085  # [m]
HEAD_LIFT = 0.07  # [m] skull centre above the SMPL head joint
LEFT_RGBA = (0.95, 0.55, 0.50, 1.0)
RIGHT_RGBA = (0.55, 0.85, 0.55, 1.0)
CENTRE_RGBA = (0.45, 0.60, 0.90, 1.0)


def _side(joint: int) -> str:
    name = JOINT_NAMES[joint]
    return "left" if name.startswith("l_") else "right" if name.startswith("r_") else "centre"


_RGBA = {"left": LEFT_RGBA, "right": RIGHT_RGBA, "centre": CENTRE_RGBA}
BONES: tuple[tuple[int, int], ...] = tuple((p, c) for c, p in enumerate(PARENTS) if p >= 0)
BONE_RGBA: tuple[tuple[float, ...], ...] = tuple(_RGBA[_side(c)] for _, c in BONES)
HEAD = JOINT_NAMES.index("head")


def load_human_joints(path: Path | str, fps: float) -> HumanMotion:
    """``human_motion.npy`` as written beside ``motion.npz``: (T, 22, 3) [m], canonical z up, at ``fps``."""
    path = Path(path)
    if not path.is_file():
        raise InputError(str(path), "no such human motion file")
    try:
        joints = np.load(path, allow_pickle=False)
    except (ValueError, OSError, EOFError) as exc:
        raise InputError(str(path), f"cannot read human joints ({exc})") from None
    if joints.ndim != 3 or joints.shape[1:] != (NUM_JOINTS, 3):
        raise InputError(str(path), f"expected human joints of shape (T, {NUM_JOINTS}, 3), got {joints.shape}")
    return HumanMotion(joints=joints, fps=fps, source=str(path))


def human_offset(azimuth: float, distance: float = HUMAN_OFFSET) -> np.ndarray:
    """(3,) [m] world shift that puts the figure ``distance`` to the image's left of the robot, for a
    camera looking along ``azimuth`` [deg]."""
    az = np.radians(azimuth)
    return -distance * np.array([np.sin(az), -np.cos(az), 0.0])


def human_joints_at(human: HumanMotion, t: float) -> np.ndarray:
    """(22, 3) [m] joint positions at time ``t`` [s], linearly interpolated, held past the ends."""
    s = np.clip(t * human.fps, 0.0, human.num_frames - 1)
    i = int(np.floor(s))
    j = min(i + 1, human.num_frames - 1)
    a = s - i
    return (1.0 - a) * human.joints[i] + a * human.joints[j]


def draw_human(scene, joints: np.ndarray) -> None:
    """Append the figure for ``joints`` (22, 3) [m] to a ``mujoco.MjvScene`` after ``update_scene``."""
    import mujoco

    eye = np.eye(3).ravel()
    for (p, c), rgba in zip(BONES, BONE_RGBA, strict=True):
        if scene.ngeom >= scene.maxgeom:
            return
        geom = scene.geoms[scene.ngeom]
        mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_CAPSULE, np.zeros(3), np.zeros(3), eye, np.array(rgba))
        mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_CAPSULE, BONE_RADIUS, joints[p], joints[c])
        scene.ngeom += 1
    if scene.ngeom < scene.maxgeom:
        size = np.array([HEAD_RADIUS, 0.0, 0.0])
        centre = joints[HEAD] + [0.0, 0.0, HEAD_LIFT]
        mujoco.mjv_initGeom(
            scene.geoms[scene.ngeom], mujoco.mjtGeom.mjGEOM_SPHERE, size, centre, eye, np.array(CENTRE_RGBA)
        )
        scene.ngeom += 1
