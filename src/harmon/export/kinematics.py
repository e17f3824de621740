"""Body poses and velocities of a motion from MuJoCo's forward kinematics, in MuJoCo's model order.

The model is compiled from the robot's prepared URDF with a free joint named ``root`` on the root
link, the way every trainer that reads MuJoCo models builds it: bodies and joints in MuJoCo's
depth-first model order (a body's whole subtree before its next sibling; siblings in the URDF's
order). Two body sets:

- ``merge_fixed=True`` (MuJoCo's own default for a URDF): a link fixed to its parent is merged into
  it, leaving the root and the links moved by a joint (what an mjlab or ProtoMotions robot built
  from the same URDF has);
- ``merge_fixed=False``: every URDF link is a body (sensor frames and other fixed links included).

Only kinematics are needed, so meshes are left out (the compile takes milliseconds); body frames
are the URDF link frames either way. Velocities are those of each body frame's origin, linear and
angular in the world frame: MuJoCo's ``cvel`` (a spatial velocity about the subtree's centre of
mass) moved to the body origin, the same as ``mj_objectVelocity(mjOBJ_XBODY, local=0)``.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np

# offscreen EGL unless the user chose a backend (blank counts as unset); before the first ``import mujoco``
os.environ["MUJOCO_GL"] = os.environ.get("MUJOCO_GL", "").strip() or "egl"
import mujoco

from harmon.errors import UnknownNameError
from harmon.geometry import quat_conjugate, quat_continuous, quat_rotate
from harmon.robots.model import RobotModel

FREE_JOINT = "root"
MIN_MASS = 1e-6  # [kg] links without an <inertial> still compile (masses never enter kinematics)
MIN_INERTIA = 1e-9  # [kg m^2]


def kinematic_urdf(urdf_text: str, merge_fixed: bool) -> str:
    """The prepared URDF without visual and collision geometry, with MuJoCo compiler settings."""
    root = ET.fromstring(urdf_text)
    for old in root.findall("mujoco"):
        root.remove(old)
    for link in root.iter("link"):
        for child in [c for c in link if c.tag in ("visual", "collision")]:
            link.remove(child)
    ext = ET.Element("mujoco")
    fuse = "true" if merge_fixed else "false"
    ET.SubElement(ext, "compiler", fusestatic=fuse, boundmass=str(MIN_MASS), boundinertia=str(MIN_INERTIA))
    root.insert(0, ext)
    return ET.tostring(root, encoding="unicode")


@dataclass(frozen=True)
class BodyStates:
    """World-frame body trajectories, bodies in model order (the world body excluded)."""

    pos: np.ndarray  # (T, B, 3) [m] body frame origins
    quat: np.ndarray  # (T, B, 4) wxyz, continuous along T
    lin_vel: np.ndarray  # (T, B, 3) [m/s] velocity of each body frame origin
    ang_vel: np.ndarray  # (T, B, 3) [rad/s]


class KinematicModel:
    """The robot in MuJoCo for forward kinematics (see the module docstring)."""

    def __init__(self, robot: RobotModel, *, merge_fixed: bool = True) -> None:
        spec = mujoco.MjSpec.from_string(kinematic_urdf(robot.urdf_text, merge_fixed))
        root = spec.body(robot.spec.root_frame)
        if root is None:
            raise UnknownNameError("root body", robot.spec.root_frame, [b.name for b in spec.bodies])
        root.add_freejoint(name=FREE_JOINT)
        self.model: mujoco.MjModel = spec.compile()
        self.data = mujoco.MjData(self.model)
        self.merge_fixed = merge_fixed
        m = self.model
        hinges = [j for j in range(m.njnt) if m.jnt_type[j] != mujoco.mjtJoint.mjJNT_FREE]
        self.joint_names: tuple[str, ...] = tuple(m.joint(j).name for j in hinges)  # model order
        self.qpos_adr = np.array([m.jnt_qposadr[j] for j in hinges], dtype=int)  # (J,)
        self.dof_adr = np.array([m.jnt_dofadr[j] for j in hinges], dtype=int)  # (J,)
        free = m.joint(FREE_JOINT)
        self.root_qpos = int(free.qposadr[0])
        self.root_dof = int(free.dofadr[0])
        self.body_names: tuple[str, ...] = tuple(m.body(b).name for b in range(1, m.nbody))
        self.joint_body = tuple(m.body(m.jnt_bodyid[j]).name for j in hinges)  # the body each joint moves

    @cached_property
    def body_parents(self) -> tuple[int, ...]:
        """Index in ``body_names`` of each body's parent (-1 for a body on the world)."""
        return tuple(int(self.model.body_parentid[b]) - 1 for b in range(1, self.model.nbody))

    def qpos(self, root_pos: np.ndarray, root_quat: np.ndarray, joint_pos: np.ndarray) -> np.ndarray:
        """(T, nq) configurations; ``joint_pos`` (T, J) in ``joint_names`` order."""
        q = np.tile(self.model.qpos0, (len(root_pos), 1))
        q[:, self.root_qpos : self.root_qpos + 3] = root_pos
        q[:, self.root_qpos + 3 : self.root_qpos + 7] = root_quat
        q[:, self.qpos_adr] = joint_pos
        return q

    def qvel(
        self, root_quat: np.ndarray, lin_vel: np.ndarray, ang_vel: np.ndarray, joint_vel: np.ndarray
    ) -> np.ndarray:
        """(T, nv) MuJoCo velocities: the free joint's linear velocity in the world frame and its
        angular velocity in the root's own frame (MuJoCo's convention), then ``joint_vel`` (T, J)."""
        v = np.zeros((len(lin_vel), self.model.nv))
        v[:, self.root_dof : self.root_dof + 3] = lin_vel
        v[:, self.root_dof + 3 : self.root_dof + 6] = quat_rotate(quat_conjugate(root_quat), ang_vel)
        v[:, self.dof_adr] = joint_vel
        return v

    def body_states(self, qpos: np.ndarray, qvel: np.ndarray) -> BodyStates:
        """Body poses and velocities (T, B, ...) for configurations (T, nq) and velocities (T, nv)."""
        m, d = self.model, self.data
        t, nb = len(qpos), m.nbody - 1
        pos, quat = np.empty((t, nb, 3)), np.empty((t, nb, 4))
        lin, ang = np.empty((t, nb, 3)), np.empty((t, nb, 3))
        roots = m.body_rootid[1:]
        for k in range(t):
            d.qpos[:], d.qvel[:] = qpos[k], qvel[k]
            mujoco.mj_kinematics(m, d)
            mujoco.mj_comPos(m, d)
            mujoco.mj_comVel(m, d)
            pos[k], quat[k] = d.xpos[1:], d.xquat[1:]
            spin = d.cvel[1:, :3]
            ang[k] = spin
            lin[k] = d.cvel[1:, 3:] + np.cross(spin, d.xpos[1:] - d.subtree_com[roots])
        return BodyStates(pos, quat_continuous(quat), lin, ang)

    def body_index(self, name: str) -> int:
        try:
            return self.body_names.index(name)
        except ValueError:
            raise UnknownNameError("body", name, self.body_names) from None


BODY_FRAME = "world, z up; velocities of body frame origins in the world frame"  # the manifests' "frame"


def body_layout(robot: RobotModel, quaternion: str) -> dict[str, Any]:
    """A manifest's layout of a format holding every joint and body of the kinematic model in its order,
    its rotations as ``quaternion`` ("wxyz" or "xyzw") and its velocities as :data:`BODY_FRAME` says."""
    model = kinematic_model(robot)
    return {
        "joint_names": list(model.joint_names),
        "body_names": list(model.body_names),
        "quaternion": quaternion,
        "frame": BODY_FRAME,
    }


_MODELS: dict[tuple[str, bool], KinematicModel] = {}


def kinematic_model(robot: RobotModel, *, merge_fixed: bool = True) -> KinematicModel:
    """The :class:`KinematicModel` of ``robot``, built once per process."""
    key = (robot.identity, merge_fixed)
    if key not in _MODELS:
        _MODELS[key] = KinematicModel(robot, merge_fixed=merge_fixed)
    return _MODELS[key]


__all__ = [
    "BODY_FRAME",
    "FREE_JOINT",
    "BodyStates",
    "KinematicModel",
    "body_layout",
    "kinematic_model",
    "kinematic_urdf",
]
