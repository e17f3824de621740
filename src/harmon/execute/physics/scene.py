"""The MuJoCo world of the physics simulation: the robot on a free base, standing on the floor.

The model is :func:`harmon.robots.mujoco_model.build_mjspec` (same URDF and meshes, a free joint on
the root link, mimic joints as equality constraints) with, added here:

- a torque motor on every joint the whole-body controller drives, its torque range the URDF effort;
- a position servo on every finger joint (the controller holds the hands fixed; the fingers follow
  their targets on their own, gains from the spec's ``[execution]`` settings);
- rotor armature on every joint from the same settings;
- contacts between the links of one hand excluded, and those of the spec's ``collisions.ignore``.

:class:`Scene` also moves states between MuJoCo (root ``qpos`` position + quaternion wxyz, linear
velocity in the world, angular velocity in the body) and placo / Pinocchio (quaternion xyzw, both
velocities in the root frame).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from harmon.execute.physics.config import PhysicsConfig
from harmon.execute.physics.control_model import GENERIC_ARMATURE, ControlModel
from harmon.robots.model import RobotModel
from harmon.robots.mujoco_model import build_mjspec, joint_qpos_addresses, root_qpos_address

GENERIC_FINGER_KP = 3.0  # [N m/rad] finger servo stiffness where the spec gives none


@dataclass(frozen=True)
class Scene:
    model: mujoco.MjModel
    controlled: tuple[str, ...]  # joints with a torque motor: actuators 0 .. A-1
    servoed: tuple[str, ...]  # finger joints with a position servo: actuators A ..
    joint_qadr: np.ndarray  # (J,) qpos address of each of ``robot.joint_names``
    control_qadr: np.ndarray  # (A,) qpos addresses of ``controlled``
    control_vadr: np.ndarray  # (A,) dof addresses of ``controlled``
    servo_cols: np.ndarray  # (S,) columns of ``servoed`` in ``robot.joint_names``
    root_qadr: int
    root_vadr: int
    floor_geom: int
    foot_bodies: frozenset[int]  # body ids of the feet (and anything fixed below them)

    def placo_state(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """placo ``(q, qd)``: (7 + A,) and (6 + A,) from a MuJoCo state."""
        r, v = self.root_qadr, self.root_vadr
        w, x, y, z = data.qpos[r + 3 : r + 7]
        rot = np.empty(9)
        mujoco.mju_quat2Mat(rot, data.qpos[r + 3 : r + 7])
        q = np.concatenate([data.qpos[r : r + 3], [x, y, z, w], data.qpos[self.control_qadr]])
        qd = np.concatenate(
            [rot.reshape(3, 3).T @ data.qvel[v : v + 3], data.qvel[v + 3 : v + 6], data.qvel[self.control_vadr]]
        )
        return q, qd

    def root_pose(self, data: mujoco.MjData) -> np.ndarray:
        """(7,) root position [m] and quaternion wxyz."""
        return data.qpos[self.root_qadr : self.root_qadr + 7].copy()


def build_scene(robot: RobotModel, control: ControlModel, config: PhysicsConfig) -> Scene:
    """Compiled MuJoCo model of ``robot`` for the controller ``control`` (module docstring)."""
    spec = build_mjspec(robot, colored=True)
    spec.option.timestep = config.timestep
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    controlled = set(control.joints)
    servoed = tuple(n for n in robot.actuated_names if n not in controlled)
    for name in robot.joint_names:
        spec.joint(name).armature = _setting(robot, name, "armature", GENERIC_ARMATURE)
    efforts = dict(zip(control.joints, control.efforts, strict=True))
    for name in control.joints:
        motor = spec.add_actuator(name=f"tau_{name}", target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        motor.set_to_motor()
        motor.ctrllimited = True
        motor.ctrlrange = [-efforts[name], efforts[name]]
    for name in servoed:
        servo = spec.add_actuator(name=f"servo_{name}", target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        servo.set_to_position(kp=_setting(robot, name, "kp", GENERIC_FINGER_KP), dampratio=1.0)
    _exclude_contacts(spec, robot)
    model = spec.compile()
    floor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "floor")
    feet = _subtree_bodies(model, robot.spec.foot_frames)
    return Scene(
        model=model,
        controlled=control.joints,
        servoed=servoed,
        joint_qadr=joint_qpos_addresses(model, robot.joint_names),
        control_qadr=joint_qpos_addresses(model, control.joints),
        control_vadr=_dof_addresses(model, control.joints),
        servo_cols=robot.indices(servoed) if servoed else np.zeros(0, dtype=int),
        root_qadr=root_qpos_address(model),
        root_vadr=int(model.jnt_dofadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "root")]),
        floor_geom=floor,
        foot_bodies=feet,
    )


def _setting(robot: RobotModel, joint: str, key: str, default: float) -> float:
    value = robot.spec.execution.setting(joint, robot.spec.group_of(joint) or _mimic_group(robot, joint), key)
    return default if value is None else value


def _mimic_group(robot: RobotModel, joint: str) -> str | None:
    source = next((rule.source for rule in robot.mimic if rule.joint == joint), None)
    return robot.spec.group_of(source) if source else None


def _dof_addresses(model: mujoco.MjModel, joints: tuple[str, ...]) -> np.ndarray:
    ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n) for n in joints]
    return np.array([model.jnt_dofadr[i] for i in ids], dtype=int)


def _subtree_bodies(model: mujoco.MjModel, links: tuple[str, ...]) -> frozenset[int]:
    roots = {mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name) for name in links}
    out = set(roots)
    for body in range(model.nbody):
        parent = body
        while parent > 0:
            if parent in roots:
                out.add(body)
                break
            parent = int(model.body_parentid[parent])
    return frozenset(out)


def _exclude_contacts(spec: mujoco.MjSpec, robot: RobotModel) -> None:
    """The fingers of one hand touch each other and the palm by design; so do the spec's pairs."""
    for hand in ("left_hand", "right_hand"):
        bodies = [b.name for b in spec.bodies if robot.parts.get(b.name) == hand]
        for i, first in enumerate(bodies):
            for second in bodies[i + 1 :]:
                spec.add_exclude(bodyname1=first, bodyname2=second)
    for first, second in robot.spec.collisions.ignore:
        spec.add_exclude(bodyname1=first, bodyname2=second)
