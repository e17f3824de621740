"""A BVH reader: hierarchy, channels and motion block, and vectorised forward kinematics.

Conventions (those of the common BVH writers): rotation channels are intrinsic Euler angles in
degrees applied in the order listed (``Zrotation Xrotation Yrotation`` is ``Rz @ Rx @ Ry``);
where a joint has position channels, they *replace* its OFFSET as the joint's translation in its
parent frame (so a root's position channels are its absolute position). Positions stay in the
file's units and axes; :mod:`harmon.motion.importers.bvh` maps them to the canonical frame.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from itertools import chain
from pathlib import Path

import numpy as np

from harmon.errors import InputError, MotionFormatError
from harmon.geometry import euler_to_matrix
from harmon.io.sniff import KINDS, sniff

_POSITION = {"xposition": 0, "yposition": 1, "zposition": 2}
_ROTATION = {"xrotation": "x", "yrotation": "y", "zrotation": "z"}


@dataclass(frozen=True)
class BvhClip:
    """A parsed BVH file. Joints are in file order, so a parent always precedes its children."""

    source: str
    names: tuple[str, ...]  # (J,)
    parents: tuple[int, ...]  # (J,) -1 for a root
    offsets: np.ndarray  # (J, 3) [file units]
    channels: tuple[tuple[str, ...], ...]  # per joint, lower-case channel names in file order
    frame_time: float  # [s]
    motion: np.ndarray  # (T, C) channel values, C = total channel count

    @property
    def num_frames(self) -> int:
        return int(self.motion.shape[0])

    def world_positions(self) -> np.ndarray:
        """(T, J, 3) [file units] joint positions by forward kinematics."""
        num_frames, num_joints = self.num_frames, len(self.names)
        positions = np.empty((num_frames, num_joints, 3))
        rotations = np.empty((num_frames, num_joints, 3, 3))
        start = 0
        for j, chans in enumerate(self.channels):
            block = self.motion[:, start : start + len(chans)]  # (T, n_channels)
            start += len(chans)
            local_t = np.broadcast_to(self.offsets[j], (num_frames, 3)).copy()  # (T, 3)
            pos_cols = [(k, _POSITION[c]) for k, c in enumerate(chans) if c in _POSITION]
            for k, axis in pos_cols:
                local_t[:, axis] = block[:, k]
            rot_cols = [k for k, c in enumerate(chans) if c in _ROTATION]
            if rot_cols:
                order = "".join(_ROTATION[chans[k]] for k in rot_cols)
                local_r = euler_to_matrix(np.deg2rad(block[:, rot_cols]), order)  # (T, 3, 3)
            else:
                local_r = np.broadcast_to(np.eye(3), (num_frames, 3, 3))
            parent = self.parents[j]
            if parent < 0:
                positions[:, j] = local_t
                rotations[:, j] = local_r
            else:
                parent_r = rotations[:, parent]
                positions[:, j] = positions[:, parent] + np.einsum("tab,tb->ta", parent_r, local_t)
                rotations[:, j] = parent_r @ local_r
        return positions


def _fail(path: str, problem: str) -> MotionFormatError:
    return MotionFormatError(path, problem)


class _Hierarchy:
    """The HIERARCHY block's tokens read into joints: names, parents, offsets and channels."""

    def __init__(self, tokens: list[str], path: str) -> None:
        self.tokens, self.path = tokens, path
        self.names: list[str] = []
        self.parents: list[int] = []
        self.offsets: list[list[float]] = []
        self.channels: list[tuple[str, ...]] = []
        self.stack: list[int] = []  # open joints; -2 marks an End Site block

    def number(self, k: int) -> float:
        try:
            return float(self.tokens[k])
        except (IndexError, ValueError):
            shown = self.tokens[k] if k < len(self.tokens) else "EOF"
            raise _fail(self.path, f"bad number {shown!r} in HIERARCHY") from None

    def joint(self, i: int) -> int:
        """ROOT or JOINT at token ``i``; the index of the token after its ``{``."""
        tokens, tok = self.tokens, self.tokens[i]
        brace = tokens.index("{", i + 1) if "{" in tokens[i + 1 : i + 8] else -1
        if brace < i + 2:
            raise _fail(self.path, f"{tok} without a name and '{{' in HIERARCHY")
        name = " ".join(tokens[i + 1 : brace])  # a name may hold spaces
        parent = next((s for s in reversed(self.stack) if s >= 0), -1)
        if tok.upper() == "JOINT" and parent < 0:
            raise _fail(self.path, f"JOINT {name!r} outside a ROOT")
        if name in self.names:
            raise _fail(self.path, f"joint name {name!r} appears twice")
        self.names.append(name)
        self.parents.append(parent if tok.upper() == "JOINT" else -1)
        self.offsets.append([0.0, 0.0, 0.0])
        self.channels.append(())
        self.stack.append(len(self.names) - 1)
        return brace + 1

    def joint_channels(self, i: int) -> int:
        """CHANNELS at token ``i``; the index of the token after them."""
        if not self.stack or self.stack[-1] < 0:
            raise _fail(self.path, "CHANNELS outside a joint")
        count = int(self.number(i + 1))
        chans = tuple(t.lower() for t in self.tokens[i + 2 : i + 2 + count])
        unknown = [c for c in chans if c not in _POSITION and c not in _ROTATION]
        if len(chans) != count or unknown:
            raise _fail(self.path, f"joint {self.names[self.stack[-1]]!r} has bad CHANNELS {list(chans)}")
        self.channels[self.stack[-1]] = chans
        return i + 2 + count

    def step(self, i: int) -> int:
        """Read the entry at token ``i``; the index of the next one."""
        tok = self.tokens[i]
        upper = tok.upper()
        if upper in ("ROOT", "JOINT"):
            return self.joint(i)
        if upper == "END":
            if i + 2 >= len(self.tokens) or self.tokens[i + 2] != "{":
                raise _fail(self.path, "End Site without '{' in HIERARCHY")
            self.stack.append(-2)
            return i + 3
        if upper == "OFFSET":
            values = [self.number(i + 1), self.number(i + 2), self.number(i + 3)]
            if self.stack and self.stack[-1] >= 0:
                self.offsets[self.stack[-1]] = values
            return i + 4
        if upper == "CHANNELS":
            return self.joint_channels(i)
        if tok == "}":
            if not self.stack:
                raise _fail(self.path, "unbalanced '}' in HIERARCHY")
            self.stack.pop()
            return i + 1
        if upper == "HIERARCHY":
            return i + 1
        raise _fail(self.path, f"unexpected token {tok!r} in HIERARCHY")


def _parse_hierarchy(tokens: list[str], path: str):
    h = _Hierarchy(tokens, path)
    i = 0
    while i < len(tokens):
        i = h.step(i)
    if h.stack:
        raise _fail(path, "HIERARCHY ends inside an open joint (truncated file?)")
    if not h.names:
        raise _fail(path, "no ROOT joint in HIERARCHY")
    return tuple(h.names), tuple(h.parents), np.array(h.offsets, dtype=np.float64), tuple(h.channels)


def _header_value(lines: list[str], index: int, key: str, path: str) -> str:
    if index >= len(lines) or not lines[index].lower().startswith(key.lower()):
        raise _fail(path, f"expected '{key}' after MOTION")
    return lines[index].split(":", 1)[1].strip()


def read_bvh(path: Path | str) -> BvhClip:
    """Parse a BVH file; a truncated or malformed file raises :class:`MotionFormatError`."""
    path = Path(path)
    source = str(path)
    if not path.is_file():
        raise InputError(source, "no such BVH file")
    kind = sniff(path)
    if kind not in ("bvh", "text"):
        raise _fail(source, f"is {KINDS[kind]}, not a BVH file")
    text = path.read_text(encoding="utf-8-sig", errors="replace")
    match = re.search(r"^\s*MOTION\s*$", text, flags=re.MULTILINE)
    if match is None:
        raise _fail(source, "no MOTION section (truncated or not a BVH file)")
    names, parents, offsets, channels = _parse_hierarchy(text[: match.start()].split(), source)
    lines = [ln.strip() for ln in text[match.end() :].splitlines() if ln.strip()]
    try:
        frames = int(_header_value(lines, 0, "Frames:", source))
        frame_time = float(_header_value(lines, 1, "Frame Time:", source))
    except ValueError:
        raise _fail(source, "bad 'Frames:' or 'Frame Time:' value") from None
    if frames < 1 or not (np.isfinite(frame_time) and frame_time > 0):
        raise _fail(source, f"needs Frames >= 1 and Frame Time > 0, got {frames} and {frame_time}")
    rows = [ln.split() for ln in lines[2 : 2 + frames]]
    if len(rows) < frames:
        raise _fail(source, f"truncated: header says {frames} frames, file has {len(rows)}")
    width = sum(len(c) for c in channels)
    for k, row in enumerate(rows):
        if len(row) != width:
            raise _fail(source, f"frame {k} has {len(row)} values, expected {width} (truncated line?)")
    try:
        motion = np.array(list(chain.from_iterable(rows)), dtype=np.float64).reshape(frames, width)
    except ValueError:
        raise _fail(source, "motion block holds a value that is not a number") from None
    if not np.all(np.isfinite(motion)):
        bad = int(np.argwhere(~np.isfinite(motion))[0, 0])
        raise _fail(source, f"frame {bad} holds NaN or infinite values")
    return BvhClip(source, names, parents, offsets, channels, frame_time, motion)
