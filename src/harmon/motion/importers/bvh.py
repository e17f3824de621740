"""BVH motion capture -> canonical :class:`HumanMotion` on the 22-joint SMPL skeleton.

Joint names are mapped by a preset detected from the names (``bandai``, ``smpl22``) or a user
mapping (see :mod:`harmon.motion.importers.bvh_map`). Units and up axis are detected unless the
mapping sets them: the up axis is the file axis along which the head sits above the ankles (median
over the clip), and the unit follows the head-above-ankle height (under 5 units: metres; under 500:
centimetres; else millimetres).
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

import numpy as np

from harmon.errors import InputError
from harmon.motion.canonical import detect_up_axis, up_axis_rotation
from harmon.motion.importers.bvh_map import BvhMapping, resolve_mapping
from harmon.motion.importers.bvh_reader import BvhClip, read_bvh
from harmon.motion.importers.common import ImportOptions, check_fps, finish
from harmon.skeleton import INDEX, JOINT_NAMES
from harmon.types import HumanMotion

log = logging.getLogger(__name__)


def mapped_joints(clip: BvhClip, mapping: BvhMapping) -> np.ndarray:
    """(T, 22, 3) [file units, file axes] SMPL joint positions from the clip's forward kinematics."""
    index = {name: j for j, name in enumerate(clip.names)}
    lacking = sorted(mapping.bvh_joints() - set(index))
    if lacking:
        raise InputError(
            clip.source,
            f"BVH mapping {mapping.name!r} names joints the file lacks: {', '.join(lacking)}"
            f" (joints in the file: {', '.join(clip.names)})",
        )
    world = clip.world_positions()  # (T, J, 3)
    out = np.empty((clip.num_frames, len(JOINT_NAMES), 3))
    for k, smpl_name in enumerate(JOINT_NAMES):
        spec = mapping.joints[smpl_name]
        if isinstance(spec, str):
            out[:, k] = world[:, index[spec]]
        else:
            out[:, k] = sum(w * world[:, index[name]] for name, w in spec.items())
    return out


def detect_up(joints: np.ndarray, source: str) -> str:
    """The file's up axis; Y (the BVH custom) when the body is upright along no axis."""
    up = detect_up_axis(joints)
    if up is None:
        log.warning("%s: body is not upright along any axis; assuming Y up", source)
        return "y"
    return up


def detect_scale(joints: np.ndarray) -> float:
    """[m per file unit] from the median head-above-ankle distance (about 1.3-1.5 m for adults)."""
    ankles = 0.5 * (joints[:, INDEX["l_ankle"]] + joints[:, INDEX["r_ankle"]])
    height = float(np.median(np.linalg.norm(joints[:, INDEX["head"]] - ankles, axis=1)))
    if height < 5.0:
        return 1.0
    if height < 500.0:
        return 0.01
    return 0.001


def load_bvh(
    path: Path | str,
    bvh_map: str | Path | dict[str, Any] | BvhMapping | None = None,
    fps: float | None = None,
) -> HumanMotion:
    """A BVH clip as a canonical motion; ``fps`` overrides the file's frame time."""
    clip = read_bvh(path)
    mapping = resolve_mapping(bvh_map, clip.names, clip.source)
    joints = mapped_joints(clip, mapping)
    up = mapping.up or detect_up(joints, clip.source)
    scale = mapping.scale or detect_scale(joints)
    log.info("%s: mapping %s, up %s, %g m per unit", clip.source, mapping.name, up, scale)
    joints_zup = (joints * scale) @ up_axis_rotation(up).T
    file_fps = 1.0 / clip.frame_time
    if abs(file_fps - round(file_fps)) < 0.01:
        file_fps = float(round(file_fps))  # "Frame Time: 0.0333333" means 30 Hz
    return finish(joints_zup, check_fps(fps, file_fps, clip.source), clip.source)


def read(path: Path, options: ImportOptions) -> HumanMotion:
    """The BVH entry of :data:`harmon.motion.importers.IMPORTERS`."""
    return load_bvh(path, bvh_map=options.bvh_map, fps=options.fps)
