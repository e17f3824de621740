"""Rendering robot motions offscreen with MuJoCo: frames for the VLM, frame grids and videos.

``render_motion`` writes a motion's render files into a folder; ``MotionRenderer`` keeps the MuJoCo
model and GL context for repeated single-frame renders (``render_frame``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from harmon.lazy import lazy_exports

if TYPE_CHECKING:
    from harmon.render.camera import VIEWS, CameraPose, CameraTrack
    from harmon.render.grid import grid_layout, label_frame, make_grid, sample_frame_indices
    from harmon.render.human import load_human_joints
    from harmon.render.outputs import OUTPUT_NAMES, RenderResult, render_motion
    from harmon.render.scene import MotionRenderer
    from harmon.render.video import resample_motion

_EXPORTS = {
    "VIEWS": "harmon.render.camera",
    "CameraPose": "harmon.render.camera",
    "CameraTrack": "harmon.render.camera",
    "grid_layout": "harmon.render.grid",
    "label_frame": "harmon.render.grid",
    "make_grid": "harmon.render.grid",
    "sample_frame_indices": "harmon.render.grid",
    "load_human_joints": "harmon.render.human",
    "OUTPUT_NAMES": "harmon.render.outputs",
    "RenderResult": "harmon.render.outputs",
    "render_motion": "harmon.render.outputs",
    "MotionRenderer": "harmon.render.scene",
    "resample_motion": "harmon.render.video",
}
__getattr__ = lazy_exports(__name__, _EXPORTS)

__all__ = [
    "OUTPUT_NAMES",
    "VIEWS",
    "CameraPose",
    "CameraTrack",
    "MotionRenderer",
    "RenderResult",
    "grid_layout",
    "label_frame",
    "load_human_joints",
    "make_grid",
    "render_motion",
    "resample_motion",
    "sample_frame_indices",
]
