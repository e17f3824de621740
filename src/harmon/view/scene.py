"""The 3D scene of the viewer: for each run a robot and its human skeleton, side by side on a floor grid.

Run ``k`` stands ``k * RUN_SPACING`` to the left of the first (towards +y: seen from the front,
the runs read from left to right); its human skeleton stands ``HUMAN_OFFSET`` to the robot's right
(on the image's left, as in the renders). All runs show
the same time ``t`` [s]; a run that is shorter holds its last frame.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from harmon.render.human import BONE_RGBA, BONES, HEAD, HEAD_LIFT, HEAD_RADIUS, human_joints_at
from harmon.robots import RobotModel
from harmon.view.bodies import BodyPoses, RobotBodies
from harmon.view.runs import Run

RUN_SPACING = 2.6  # [m] between neighbouring runs
HUMAN_OFFSET = 1.0  # [m] from a robot to its human skeleton
BONE_WIDTH = 5.0  # [px] skeleton line width
GRID_RGB = (150, 152, 160)


def run_origin(k: int) -> np.ndarray:
    """(3,) [m] world position of run ``k``'s start point."""
    return np.array([0.0, RUN_SPACING * k, 0.0])


def frame_at(run: Run, t: float) -> int:
    """Motion frame of ``run`` shown at time ``t`` [s] (held at the ends)."""
    return int(np.clip(round(t * run.motion.fps), 0, run.motion.num_frames - 1))


@dataclass
class _RunNodes:
    run: Run
    origin: np.ndarray  # (3,) [m]
    poses: BodyPoses
    links: list[Any]  # viser frame handles, one per link mesh
    bones: Any | None  # line segments handle
    head: Any | None  # head sphere handle
    shown: int = -1  # frame index on screen


class ViewerScene:
    """Adds every run to ``server.scene`` and moves them to a time with :meth:`show`."""

    def __init__(self, server: Any, runs: list[Run]) -> None:
        self.server = server
        self.runs = runs
        self._bodies: dict[str, RobotBodies] = {}
        scene = server.scene
        width = RUN_SPACING * max(1, len(runs)) + 6.0
        scene.add_grid(
            "/floor",
            width=width + 20.0,
            height=width + 20.0,
            cell_size=0.5,
            section_size=1.0,
            cell_color=GRID_RGB,
            section_color=(110, 112, 120),
            position=(0.0, RUN_SPACING * (len(runs) - 1) / 2, 0.0),
            plane="xy",
        )
        self.nodes = [self._add_run(k, run) for k, run in enumerate(runs)]
        self.show(0.0)

    def bodies(self, robot: RobotModel) -> RobotBodies:
        if robot.identity not in self._bodies:
            self._bodies[robot.identity] = RobotBodies(robot)
        return self._bodies[robot.identity]

    def _add_run(self, k: int, run: Run) -> _RunNodes:
        scene = self.server.scene
        origin = run_origin(k)
        bodies = self.bodies(run.robot)
        scene.add_frame(f"/run{k}", position=tuple(origin), show_axes=False)
        links = [
            scene.add_mesh_simple(
                f"/run{k}/robot/{mesh.name}",
                vertices=mesh.vertices,
                faces=mesh.faces,
                color=mesh.rgb,
                flat_shading=False,
                cast_shadow=False,
                receive_shadow=False,
            )
            for mesh in bodies.meshes
        ]
        scene.add_label(f"/run{k}/name", run.name, position=(0.0, 0.0, 2.15))
        bones = head = None
        if run.human is not None:
            colors = np.array([[c[:3], c[:3]] for c in BONE_RGBA], dtype=np.float32)
            bones = scene.add_line_segments(
                f"/run{k}/human/bones",
                points=np.zeros((len(BONES), 2, 3), dtype=np.float32),
                colors=(255 * colors).astype(np.uint8),
                line_width=BONE_WIDTH,
            )
            head = scene.add_icosphere(f"/run{k}/human/head", radius=HEAD_RADIUS, color=(115, 153, 230))
        return _RunNodes(run, origin, bodies.poses(run.motion), links, bones, head)

    def pelvis(self, t: float) -> np.ndarray:
        """(3,) [m] world position of the first run's pelvis at ``t``."""
        node = self.nodes[0]
        return node.origin + node.run.motion.root_pos[frame_at(node.run, t)]

    def show(self, t: float) -> None:
        """Pose every run at time ``t`` [s]."""
        with self.server.atomic():
            for node in self.nodes:
                index = frame_at(node.run, t)
                if index == node.shown:
                    continue
                node.shown = index
                for b, link in enumerate(node.links):
                    link.position = tuple(node.poses.position[index, b])
                    link.wxyz = tuple(node.poses.wxyz[index, b])
                if node.bones is not None and node.head is not None and node.run.human is not None:
                    joints = human_joints_at(node.run.human, t) + [0.0, -HUMAN_OFFSET, 0.0]
                    node.bones.points = np.array([[joints[p], joints[c]] for p, c in BONES], dtype=np.float32)
                    node.head.position = tuple(joints[HEAD] + [0.0, 0.0, HEAD_LIFT])
