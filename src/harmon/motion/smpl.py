"""The SMPL body model's skeleton: rest joints as a function of shape, and posed joint positions.

Only joint positions are computed (no skinning). A model file is an ``.npz`` with ``v_template``
(V, 3), ``shapedirs`` (V, 3, B), ``J_regressor`` (J, V) and ``kintree_table`` (2, J); ``weights``,
``posedirs`` and ``f`` may be present and are not needed. SMPL (24 joints), SMPL-H (52) and SMPL-X
(55) files all work; their first 22 joints are the HumanML3D skeleton in the same order. The model's
own rest frame is Y up, facing +Z, the body's left on +X.
"""

from __future__ import annotations

import logging
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from harmon.errors import InputError, MotionFormatError
from harmon.geometry import axis_angle_to_matrix, rot_z
from harmon.motion.canonical import YUP_TO_ZUP
from harmon.skeleton import NUM_JOINTS

log = logging.getLogger(__name__)

REQUIRED_KEYS = ("v_template", "shapedirs", "J_regressor", "kintree_table")

# (3, 3) rotation from the model's rest frame (Y up, facing +Z, left +X) to Harmon's canonical axes
# (Z up, facing +X, left +Y): turn Y up to Z up, then a quarter turn about z.
REST_TO_CANONICAL = rot_z(np.pi / 2) @ YUP_TO_ZUP


def _read_npz(path: Path) -> dict[str, np.ndarray]:
    try:
        npz = np.load(path, allow_pickle=False)
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as exc:
        raise InputError(str(path), f"SMPL model cannot be read as .npz ({exc})") from None
    if not isinstance(npz, np.lib.npyio.NpzFile):
        raise InputError(str(path), "SMPL model must be an .npz archive")
    with npz:
        missing = [k for k in REQUIRED_KEYS if k not in npz.files]
        if missing:
            raise InputError(str(path), f"SMPL model lacks keys {missing} (has {sorted(npz.files)})")
        out: dict[str, np.ndarray] = {}
        for key in REQUIRED_KEYS:
            try:
                out[key] = npz[key]
            except ValueError:  # an object array, e.g. a pickled scipy sparse J_regressor
                out[key] = _pickled_dense(path, key)
    return out


def _pickled_dense(path: Path, key: str) -> np.ndarray:
    log.info("%s: reading pickled %s (load only model files you trust)", path, key)
    with np.load(path, allow_pickle=True) as npz:
        value = npz[key]
    value = value.item() if value.dtype == object and value.shape == () else value
    return np.asarray(value.toarray() if hasattr(value, "toarray") else value, dtype=np.float64)


@dataclass(frozen=True)
class SmplModel:
    source: str
    v_template: np.ndarray  # (V, 3) [m] mean-shape vertices, rest frame
    shapedirs: np.ndarray  # (V, 3, B) [m] vertex offset per unit shape coefficient
    j_regressor: np.ndarray  # (J, V) rows are convex combinations of vertices
    parents: tuple[int, ...]  # (J,) -1 for the root

    @classmethod
    def load(cls, path: Path | str) -> SmplModel:
        path = Path(path)
        if not path.is_file():
            raise InputError(str(path), "no such SMPL model file")
        data = _read_npz(path)
        source = str(path)
        try:
            v_template = np.asarray(data["v_template"], dtype=np.float64)
            shapedirs = np.asarray(data["shapedirs"], dtype=np.float64)
            j_regressor = np.asarray(data["J_regressor"], dtype=np.float64)
            kintree = np.asarray(data["kintree_table"]).astype(np.int64)
        except (TypeError, ValueError) as exc:
            raise InputError(source, f"SMPL model arrays are not numeric ({exc})") from None
        num_vertices = v_template.shape[0] if v_template.ndim == 2 else -1
        if v_template.ndim != 2 or v_template.shape[1] != 3:
            raise InputError(source, f"v_template must be (V, 3), got {v_template.shape}")
        if shapedirs.ndim == 2 and shapedirs.shape[0] == 3 * num_vertices:
            shapedirs = shapedirs.reshape(num_vertices, 3, -1)
        if shapedirs.ndim != 3 or shapedirs.shape[:2] != (num_vertices, 3):
            raise InputError(source, f"shapedirs must be ({num_vertices}, 3, B), got {shapedirs.shape}")
        if j_regressor.ndim != 2 or j_regressor.shape[1] != num_vertices or j_regressor.shape[0] < NUM_JOINTS:
            raise InputError(
                source, f"J_regressor must be (J >= {NUM_JOINTS}, {num_vertices}), got {j_regressor.shape}"
            )
        num_joints = j_regressor.shape[0]
        if kintree.shape != (2, num_joints):
            raise InputError(source, f"kintree_table must be (2, {num_joints}), got {kintree.shape}")
        parents = [-1] * num_joints
        for parent, child in kintree.T:
            if not 0 <= child < num_joints:
                raise InputError(source, f"kintree_table names joint {child} outside 0..{num_joints - 1}")
            parents[child] = -1 if (parent < 0 or parent >= num_joints) else int(parent)
        if parents[0] != -1 or any(not 0 <= p < j for j, p in enumerate(parents) if j > 0):
            raise InputError(source, "kintree_table must list each joint after its parent, root first")
        for name, array in (("v_template", v_template), ("shapedirs", shapedirs), ("J_regressor", j_regressor)):
            if not np.all(np.isfinite(array)):
                raise InputError(source, f"SMPL model {name} holds NaN or infinite values")
        return cls(source, v_template, shapedirs, j_regressor, tuple(parents))

    @property
    def num_joints(self) -> int:
        return len(self.parents)

    @property
    def num_betas(self) -> int:
        return int(self.shapedirs.shape[2])

    def _betas(self, betas: np.ndarray | None) -> np.ndarray:
        """(B,) shape coefficients padded with zeros or truncated to the model's count."""
        out = np.zeros(self.num_betas)
        if betas is None:
            return out
        betas = np.asarray(betas, dtype=np.float64).reshape(-1)
        n = min(len(betas), self.num_betas)
        if np.any(betas[n:] != 0):
            log.info("%s: model has %d shape coefficients; ignoring %d more", self.source, n, len(betas) - n)
        out[:n] = betas[:n]
        return out

    def rest_joints_linear(self, canonical: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """``J0`` (J, 3) [m] and ``A`` (J, 3, B) [m] with ``rest_joints(b) = J0 + A @ b``.

        ``canonical``: both expressed in Harmon's axes (z up, facing +x, left +y) instead of the
        model's rest frame (rotated only; J0 is not moved to the origin).
        """
        j0 = self.j_regressor @ self.v_template
        a = np.einsum("jv,vcb->jcb", self.j_regressor, self.shapedirs)
        if canonical:
            j0 = j0 @ REST_TO_CANONICAL.T
            a = np.einsum("cd,jdb->jcb", REST_TO_CANONICAL, a)
        return j0, a

    def rest_joints(self, betas: np.ndarray | None = None) -> np.ndarray:
        """(J, 3) [m] joint positions in the rest (T) pose for shape ``betas``, rest frame."""
        shaped = self.v_template + self.shapedirs @ self._betas(betas)
        return self.j_regressor @ shaped

    def joints(self, poses: np.ndarray, trans: np.ndarray | None = None, betas: np.ndarray | None = None) -> np.ndarray:
        """(T, J, 3) [m] posed joint positions.

        ``poses`` (T, 3 K) [rad] axis-angle per joint, root first (K may differ from J: missing
        joints stay at rest, extra ones are ignored); ``trans`` (T, 3) [m] added to every joint.
        """
        poses = np.asarray(poses, dtype=np.float64)
        if poses.ndim != 2 or poses.shape[1] % 3 or poses.shape[1] < 3:
            raise MotionFormatError(self.source, f"poses must be (T, 3 K), got {poses.shape}")
        num_frames = poses.shape[0]
        count = min(poses.shape[1] // 3, self.num_joints)
        rotvec = np.zeros((num_frames, self.num_joints, 3))
        rotvec[:, :count] = poses[:, : 3 * count].reshape(num_frames, count, 3)
        local_r = axis_angle_to_matrix(rotvec)  # (T, J, 3, 3)
        rest = self.rest_joints(betas)  # (J, 3)
        world_r = np.empty_like(local_r)
        world_p = np.empty((num_frames, self.num_joints, 3))
        for j, parent in enumerate(self.parents):
            if parent < 0:
                world_r[:, j] = local_r[:, j]
                world_p[:, j] = rest[j]
            else:
                world_r[:, j] = world_r[:, parent] @ local_r[:, j]
                world_p[:, j] = world_p[:, parent] + world_r[:, parent] @ (rest[j] - rest[parent])
        if trans is not None:
            trans = np.asarray(trans, dtype=np.float64)
            if trans.shape != (num_frames, 3):
                raise MotionFormatError(self.source, f"trans must be ({num_frames}, 3), got {trans.shape}")
            world_p = world_p + trans[:, None, :]
        return world_p
