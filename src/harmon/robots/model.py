"""A robot (built-in name or spec file) loaded into Pinocchio with a free-flyer root."""

from __future__ import annotations

import difflib
import json
from collections.abc import Iterable
from functools import cached_property
from pathlib import Path

import numpy as np
import pinocchio as pin

from harmon.errors import UnknownNameError
from harmon.geometry import wxyz_to_xyzw
from harmon.io.motion_file import RobotRecord
from harmon.robots.parts import KinematicTree, link_parts
from harmon.robots.registry import get_spec, spec_reference
from harmon.robots.spec import RobotSpec, SpecError
from harmon.robots.urdf import MimicRule, content_hash, mimic_rules, package_dirs, prepared_urdf, urdf_bytes, urdf_path
from harmon.types import RobotMotion


class RobotModel:
    """Kinematics, limits and mimic rules of one robot.

    ``joint_names`` lists every movable URDF joint (mimic joints included) in Pinocchio's
    order; a joint vector ``joint_pos`` (J,) or (T, J) follows that order.
    """

    def __init__(self, spec: RobotSpec) -> None:
        self.spec = spec
        self.urdf_path: Path = urdf_path(spec)
        self.urdf_text: str = prepared_urdf(self.urdf_path, package_dirs(spec))  # see robots/urdf.py
        self.identity: str = model_identity(spec, self.urdf_path)
        self.model: pin.Model = pin.buildModelFromXML(self.urdf_text, pin.JointModelFreeFlyer())
        self._add_frames()
        self.data: pin.Data = self.model.createData()
        names = [self.model.names[i] for i in range(2, self.model.njoints)]
        multi = [n for n in names if self.model.joints[self.model.getJointId(n)].nq != 1]
        if multi:
            raise SpecError(str(self.urdf_path), "joint", f"{multi[0]!r} is not a 1-DoF joint (revolute or prismatic)")
        self.joint_names: tuple[str, ...] = tuple(names)
        self._q_index = {n: self.model.joints[self.model.getJointId(n)].idx_q for n in names}
        idx = np.array([self._q_index[n] for n in names])
        self.lower: np.ndarray = self.model.lowerPositionLimit[idx].copy()  # (J,) [rad]
        self.upper: np.ndarray = self.model.upperPositionLimit[idx].copy()  # (J,) [rad]
        vel = self.model.velocityLimit[idx - 1].copy()  # idx_v = idx_q - 1 for 1-DoF joints
        vel[vel <= 0] = spec.default_finger_velocity
        self.velocity: np.ndarray = vel  # (J,) [rad/s], URDF or documented default
        self.mimic: list[MimicRule] = mimic_rules(self.urdf_text)
        self.mimic_joints = frozenset(r.joint for r in self.mimic)
        self._check_spec()

    def _add_frames(self) -> None:
        """The spec's extra frames, each fixed to its parent link."""
        for name, extra in self.spec.frames.items():
            if self.model.existFrame(name):
                raise SpecError(self.spec.label, f"frames.{name}", "the URDF already has a frame of that name")
            if not self.model.existFrame(extra.parent):
                names = [f.name for f in self.model.frames]
                raise SpecError(
                    self.spec.label, f"frames.{name}.parent", f"no link {extra.parent!r}{_close(extra.parent, names)}"
                )
            parent = self.model.frames[self.model.getFrameId(extra.parent)]
            placement = parent.placement * pin.SE3(np.eye(3), np.array(extra.xyz, dtype=float))
            self.model.addFrame(
                pin.Frame(
                    name, parent.parentJoint, self.model.getFrameId(extra.parent), placement, pin.FrameType.OP_FRAME
                )
            )

    # ---- names ---------------------------------------------------------------------------
    def _check_spec(self) -> None:
        """Every joint and frame the spec names exists in the URDF (else one SpecError line)."""
        spec = self.spec
        joints: list[tuple[str, Iterable[str]]] = [(f"groups.{g}", js) for g, js in spec.groups.items()]
        joints += [(f"hands.{side}", hand.joints()) for side, hand in spec.hands.items()]
        joints += [
            (f"arms.{s}", (spec.arms.side(s).shoulder_roll, *spec.arms.side(s).wrist)) for s in ("left", "right")
        ]
        joints += [("retarget.t_pose", spec.t_pose), ("retarget.stand_pose", spec.stand_pose)]
        joints += [("execution.joints", spec.execution.joints)]
        if spec.adapters.grx is not None:
            joints.append(("adapters.grx.joints", spec.adapters.grx.joints))
        for field, names in joints:
            for j in names:
                if j not in self._q_index:
                    raise SpecError(
                        spec.label,
                        field,
                        f"no movable joint {j!r} in {self.urdf_path.name}{_close(j, self.joint_names)}",
                    )
        frames = [fr.name for fr in self.model.frames]
        named = [(f"keypoints.{k}", f) for k, f in spec.keypoints.items()]
        named += [(f"retarget.frames.{k}", f) for k, f in spec.retarget_frames.items()]
        named += [("collisions.ignore", link) for pair in spec.collisions.ignore for link in pair]
        for field, frame in named:
            if not self.model.existFrame(frame):
                raise SpecError(
                    spec.label, field, f"no frame {frame!r} in {self.urdf_path.name}{_close(frame, frames)}"
                )
        root = _root_link(self.model)
        if spec.root_frame != root:
            raise SpecError(spec.label, "root_frame", f"is {spec.root_frame!r}, but the URDF's root link is {root!r}")

    def index(self, joint: str) -> int:
        """Column of ``joint`` in ``joint_names``."""
        try:
            return self.joint_names.index(joint)
        except ValueError:
            raise UnknownNameError("joint", joint, self.joint_names) from None

    def indices(self, joints: tuple[str, ...] | list[str]) -> np.ndarray:
        return np.array([self.index(j) for j in joints], dtype=int)

    def group_indices(self, group: str) -> np.ndarray:
        if group not in self.spec.groups:
            raise UnknownNameError("joint group", group, self.spec.groups)
        return self.indices(self.spec.groups[group])

    @property
    def reference(self) -> str:
        """How to ask for this robot again (``load_robot``): its name when built in, else its spec file."""
        return spec_reference(self.spec) or self.spec.name

    @property
    def record(self) -> RobotRecord:
        """What a saved motion records of this robot (``motion.npz``'s ``robot_spec`` and ``robot_hash``)."""
        return RobotRecord(spec=spec_reference(self.spec) or "", hash=self.identity)

    @cached_property
    def tree(self) -> KinematicTree:
        """Links and joints of the (prepared) URDF."""
        return KinematicTree.of(self.urdf_text)

    @cached_property
    def parts(self) -> dict[str, str]:
        """URDF link -> body part (``robots/parts.py``)."""
        return link_parts(self.tree, self.spec)

    @cached_property
    def actuated_names(self) -> tuple[str, ...]:
        """Movable joints that are not mimic joints."""
        return tuple(n for n in self.joint_names if n not in self.mimic_joints)

    def frame_id(self, frame: str) -> int:
        if not self.model.existFrame(frame):
            raise UnknownNameError("frame", frame, [f.name for f in self.model.frames])
        return self.model.getFrameId(frame)

    # ---- configurations ------------------------------------------------------------------
    def apply_mimic(self, joint_pos: np.ndarray) -> np.ndarray:
        """Copy of ``joint_pos`` (..., J) with every mimic joint following its URDF rule."""
        out = np.array(joint_pos, dtype=np.float64, copy=True)
        for rule in self.mimic:
            out[..., self.index(rule.joint)] = rule.multiplier * out[..., self.index(rule.source)] + rule.offset
        return out

    def clip(self, joint_pos: np.ndarray) -> np.ndarray:
        return np.clip(joint_pos, self.lower, self.upper)

    def neutral_joint_pos(self) -> np.ndarray:
        return np.zeros(len(self.joint_names))

    def stand_joint_pos(self) -> np.ndarray:
        """(J,) [rad] the standing pose (``retarget.stand_pose``; the zero pose where it is empty)."""
        q = self.neutral_joint_pos()
        for joint, value in self.spec.stand_pose.items():
            q[self.index(joint)] = value
        return q

    def t_pose_joint_pos(self) -> np.ndarray:
        q = self.neutral_joint_pos()
        for joint, value in self.spec.t_pose.items():
            q[self.index(joint)] = value
        return q

    def to_q(self, root_pos: np.ndarray, root_quat_wxyz: np.ndarray, joint_pos: np.ndarray) -> np.ndarray:
        """Pinocchio configuration(s) (..., nq) from base pose and joint vector."""
        root_pos = np.asarray(root_pos, dtype=np.float64)
        lead = root_pos.shape[:-1]
        q = np.zeros((*lead, self.model.nq))
        q[..., :3] = root_pos
        q[..., 3:7] = wxyz_to_xyzw(np.asarray(root_quat_wxyz, dtype=np.float64))
        q[..., 7:] = joint_pos
        return q

    # ---- kinematics ------------------------------------------------------------------------
    def frame_placements(self, q: np.ndarray, frames: list[str]) -> tuple[np.ndarray, np.ndarray]:
        """World positions (T, F, 3) [m] and rotations (T, F, 3, 3) of ``frames`` for q (T, nq)."""
        q = np.atleast_2d(q)
        ids = [self.frame_id(f) for f in frames]
        pos = np.empty((len(q), len(ids), 3))
        rot = np.empty((len(q), len(ids), 3, 3))
        for t, qt in enumerate(q):
            pin.forwardKinematics(self.model, self.data, qt)
            for k, fid in enumerate(ids):
                placement = pin.updateFramePlacement(self.model, self.data, fid)
                pos[t, k] = placement.translation
                rot[t, k] = placement.rotation
        return pos, rot

    def neutral_rotations(self, frames: list[str] | tuple[str, ...]) -> np.ndarray:
        """(F, 3, 3) world rotations of ``frames`` at zero joint angles with an identity root.

        A frame's rotation times the transpose of its neutral rotation says how the frame turned
        from the robot's neutral pose (x forward, z up for every frame).
        """
        q = self.to_q(np.zeros(3), np.array([1.0, 0.0, 0.0, 0.0]), self.neutral_joint_pos())
        return self.frame_placements(q, list(frames))[1][0]

    def motion_frames(self, motion: RobotMotion, frames: list[str]) -> tuple[np.ndarray, np.ndarray]:
        """Forward kinematics of a robot motion: (T, F, 3) positions, (T, F, 3, 3) rotations."""
        q = self.to_q(motion.root_pos, motion.root_quat, self.reorder(motion))
        return self.frame_placements(q, frames)

    def reorder(self, motion: RobotMotion) -> np.ndarray:
        """Joint matrix (T, J) of ``motion`` in this model's joint order."""
        if motion.joint_names == self.joint_names:
            return motion.joint_pos
        cols = [motion.joint_index(n) for n in self.joint_names]
        return motion.joint_pos[:, cols]

    def make_motion(
        self,
        fps: float,
        joint_pos: np.ndarray,
        root_pos: np.ndarray,
        root_quat: np.ndarray,
        text: str = "",
        source: str = "",
    ) -> RobotMotion:
        return RobotMotion(
            robot=self.spec.name,
            fps=fps,
            joint_names=self.joint_names,
            joint_pos=self.apply_mimic(joint_pos),
            root_pos=root_pos,
            root_quat=root_quat,
            text=text,
            source=source,
        )


def _close(name: str, valid: Iterable[str]) -> str:
    near = difflib.get_close_matches(name, list(valid), n=1)
    return f" (did you mean {near[0]!r}?)" if near else ""


def _root_link(model: pin.Model) -> str:
    """The URDF link carried by the free-flyer (the first body frame on joint 1)."""
    return next(f.name for f in model.frames if f.parentJoint == 1 and f.type == pin.FrameType.BODY)


def model_identity(spec: RobotSpec, urdf: Path) -> str:
    """Hash of the URDF's content and the spec's (not their names): the key of every per-robot cache."""
    described = spec.model_dump(mode="json", exclude={"spec_file"})
    return content_hash(urdf_bytes(urdf), json.dumps(described, sort_keys=True).encode())


_MODELS: dict[tuple[str, str], RobotModel] = {}  # (identity, spec file) -> model


def load_robot(robot: str | RobotSpec = "gr1t1") -> RobotModel:
    """The robot ``robot`` (built-in name, spec file path, or a spec), cached by identity and spec file.

    Commands call it once for a ``--robot`` option (``harmon.robots.saved.open_motion`` for a saved
    motion) and hand the model to every stage; library code never looks a motion's robot up by name.
    """
    spec = robot if isinstance(robot, RobotSpec) else get_spec(robot)
    key = (model_identity(spec, urdf_path(spec)), str(spec.spec_file))  # equal copies keep their own file
    if key not in _MODELS:
        _MODELS[key] = RobotModel(spec)
    return _MODELS[key]
