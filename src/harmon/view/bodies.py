"""The robot as meshes for the browser: one mesh per link, coloured as in the renders, posed per frame.

The meshes are those of the MuJoCo render model (``harmon.robots.mujoco_model.build_model``: the
URDF's visual meshes reduced to the render triangle budget, coloured by arm side from the robot
spec), merged per body in the body frame. Poses come from MuJoCo forward kinematics of each
frame, so the viewer shows exactly what the video shows.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harmon.geometry import matrix_to_quat, quat_rotate
from harmon.robots.model import RobotModel
from harmon.robots.mujoco_model import VISUAL_GROUP, build_model, joint_qpos_addresses, mujoco, qpos_from_motion
from harmon.types import RobotMotion


@dataclass(frozen=True)
class BodyMesh:
    """The visual geometry of one link, in the link's frame."""

    name: str
    body: int  # MuJoCo body id
    vertices: np.ndarray  # (V, 3) float32 [m]
    faces: np.ndarray  # (F, 3) uint32
    rgb: tuple[int, int, int]  # 0..255


@dataclass(frozen=True)
class BodyPoses:
    """World poses of the meshed links over a motion."""

    position: np.ndarray  # (T, B, 3) [m]
    wxyz: np.ndarray  # (T, B, 4)


class RobotBodies:
    """Meshes and forward kinematics of one robot for the viewer."""

    def __init__(self, robot: RobotModel) -> None:
        self.robot = robot
        self.model = build_model(robot, scene=False)
        self.data = mujoco.MjData(self.model)
        self.meshes = self._meshes()

    def _meshes(self) -> tuple[BodyMesh, ...]:
        m = self.model
        per_body: dict[int, list[tuple[np.ndarray, np.ndarray, np.ndarray]]] = {}
        for g in np.flatnonzero((m.geom_group == VISUAL_GROUP) & (m.geom_type == mujoco.mjtGeom.mjGEOM_MESH)):
            mesh = int(m.geom_dataid[g])
            v0, nv = int(m.mesh_vertadr[mesh]), int(m.mesh_vertnum[mesh])
            f0, nf = int(m.mesh_faceadr[mesh]), int(m.mesh_facenum[mesh])
            local = quat_rotate(np.tile(m.geom_quat[g], (nv, 1)), m.mesh_vert[v0 : v0 + nv]) + m.geom_pos[g]
            per_body.setdefault(int(m.geom_bodyid[g]), []).append((local, m.mesh_face[f0 : f0 + nf], m.geom_rgba[g]))
        out = []
        for body, parts in sorted(per_body.items()):
            verts, faces, offset = [], [], 0
            for v, f, _ in parts:
                verts.append(v)
                faces.append(f + offset)
                offset += len(v)
            rgba = parts[0][2]
            rgb = (int(round(255 * rgba[0])), int(round(255 * rgba[1])), int(round(255 * rgba[2])))
            out.append(
                BodyMesh(
                    name=m.body(body).name,
                    body=body,
                    vertices=np.concatenate(verts).astype(np.float32),
                    faces=np.concatenate(faces).astype(np.uint32),
                    rgb=rgb,
                )
            )
        return tuple(out)

    def poses(self, motion: RobotMotion) -> BodyPoses:
        """Link poses at every frame of ``motion`` (a motion of this robot)."""
        addresses = joint_qpos_addresses(self.model, motion.joint_names)
        qpos = qpos_from_motion(self.model, motion, np.arange(motion.num_frames), addresses=addresses)
        ids = np.array([b.body for b in self.meshes], dtype=int)
        position = np.empty((motion.num_frames, len(ids), 3))
        rotation = np.empty((motion.num_frames, len(ids), 3, 3))
        for t, q in enumerate(qpos):
            self.data.qpos[:] = q
            mujoco.mj_kinematics(self.model, self.data)
            position[t] = self.data.xpos[ids]
            rotation[t] = self.data.xmat[ids].reshape(-1, 3, 3)
        return BodyPoses(position=position, wxyz=matrix_to_quat(rotation))
