"""``harmon view``: output folders in the browser, through a local viser server.

viser (``pip install "harmon[view]"``) ships its web client inside the Python wheel, so the viewer
works offline; its 3D scene, side panel, uPlot charts and scene recordings are used as they are.
The side panel holds the playback controls (play / pause, frame slider, speed, frame and time),
the plan's action timeline, each run's description, the joint plots (position against the URDF
limits, velocity against the velocity limit) and the editing rounds. Every run shows the same time.
"""

from __future__ import annotations

import contextlib
import io
import logging
import threading
import time
from pathlib import Path
from typing import Any

import numpy as np

from harmon.errors import InputError, MissingDependencyError
from harmon.view.html import description_html, rounds_html, timeline_html
from harmon.view.runs import Run
from harmon.view.scene import HUMAN_OFFSET, RUN_SPACING, ViewerScene

log = logging.getLogger(__name__)

SPEEDS = ("0.25", "0.5", "1", "2")
SCALES: dict[str, Any] = {"x": {"time": False}}  # seconds on the x axis, not dates
TICK = 1.0 / 30.0  # [s] playback update period
TIMELINE_PERIOD = 0.25  # [s] the timeline cursor moves at most this often while playing
CAMERA_OFFSET = np.array([3.2, 0.0, 0.7])  # [m] initial camera from the look-at point: in front, a bit above


def import_viser() -> Any:
    try:
        import viser
    except ImportError:
        raise MissingDependencyError("harmon view", 'the viser package: pip install "harmon[view]"') from None
    return viser


class Viewer:
    """A viser server showing ``runs``; :meth:`close` stops it."""

    def __init__(self, runs: list[Run], *, host: str = "127.0.0.1", port: int = 8080) -> None:
        if not runs:
            raise InputError("view", "no output folder to show")
        viser = import_viser()
        self.runs = runs
        self.fps = max(r.motion.fps for r in runs)
        self.duration = max(r.motion.duration for r in runs)
        self.num_frames = int(round(self.duration * self.fps)) + 1
        try:
            with contextlib.redirect_stdout(io.StringIO()):  # viser prints a banner; the library does not
                self.server = viser.ViserServer(host=host, port=port, label="Harmon", verbose=False)
        except OSError as exc:
            raise InputError(f"{host}:{port}", f"cannot listen there ({exc.strerror or exc})") from None
        # Nothing leaves this machine: no share-URL tunnel (viser's share button calls an outside server).
        self.server.request_share_url = lambda *args, **kwargs: None
        self.server.gui.configure_theme(show_share_button=False, control_width="large")
        self.server.scene.set_up_direction("+z")
        self.scene = ViewerScene(self.server, runs)
        middle = np.array([0.0, RUN_SPACING * (len(runs) - 1) / 2 - HUMAN_OFFSET / 2, 0.9])
        self.server.initial_camera.look_at = tuple(middle)
        self.server.initial_camera.position = tuple(middle + CAMERA_OFFSET * (1.0 + 0.4 * (len(runs) - 1)))
        self._playing = threading.Event()
        self._stop = threading.Event()
        self._last_pelvis = self.scene.pelvis(0.0)
        self._t = 0.0  # [s] playback clock
        self._timeline_shown = 0.0  # [s] monotonic time of the last timeline update
        self._gui()
        self._thread = threading.Thread(target=self._play_loop, name="harmon-view-playback", daemon=True)
        self._thread.start()

    # ---- addresses ----------------------------------------------------------------------------
    @property
    def host(self) -> str:
        return str(self.server.get_host())

    @property
    def port(self) -> int:
        return int(self.server.get_port())

    @property
    def url(self) -> str:
        host = self.host if self.host not in ("0.0.0.0", "::") else "127.0.0.1"
        return f"http://{host}:{self.port}/"

    # ---- side panel ---------------------------------------------------------------------------
    def _gui(self) -> None:
        gui = self.server.gui
        with gui.add_folder("Playback"):
            self.play = gui.add_button("Pause")
            self.frame = gui.add_slider("Frame", min=0, max=max(1, self.num_frames - 1), step=1, initial_value=0)
            self.speed = gui.add_dropdown("Speed", SPEEDS, initial_value="1")
            self.follow = gui.add_checkbox("Follow pelvis", initial_value=False)
            self.readout = gui.add_html(self._readout(0))
            self.timeline = gui.add_html(self._timeline(0.0))
        with gui.add_folder("Description"):
            for run in self.runs:
                gui.add_html(description_html(run))
        with gui.add_folder("Joint plots"):
            self.plot_run = gui.add_dropdown("Run", tuple(r.name for r in self.runs), initial_value=self.runs[0].name)
            joints = self._joint_choices(self.runs[0])
            self.plot_joint = gui.add_dropdown("Joint", joints, initial_value=self._busiest_joint(self.runs[0]))
            self.position_plot = gui.add_uplot(*self._position_plot(), scales=SCALES, aspect=1.6)
            self.velocity_plot = gui.add_uplot(*self._velocity_plot(), scales=SCALES, aspect=1.6)
        with gui.add_folder("Editing rounds", expand_by_default=any(r.rounds for r in self.runs)):
            for run in self.runs:
                gui.add_html(rounds_html(run))
        self.play.on_click(lambda _: self._toggle())
        self.frame.on_update(lambda _: self._show(int(self.frame.value)))
        self.plot_run.on_update(lambda _: self._plot_run_changed())
        self.plot_joint.on_update(lambda _: self._replot())
        self._playing.set()

    def _readout(self, frame: int) -> str:
        t = frame / self.fps
        return (
            f"<div class='harmon-readout' style='font-family:monospace;font-size:0.85em'>frame {frame} / "
            f"{self.num_frames - 1} &middot; {t:.2f} s / {self.duration:.2f} s</div>"
        )

    def _timeline(self, t: float) -> str:
        return "".join(
            (f"<div style='font-size:10px;color:#333'>{r.name}</div>" if len(self.runs) > 1 else "")
            + timeline_html(r.timeline, r.motion.duration, t)
            for r in self.runs
        )

    def _toggle(self) -> None:
        if self._playing.is_set():
            self._playing.clear()
            self.play.label = "Play"
        else:
            self._playing.set()
            self.play.label = "Pause"

    def _show(self, frame: int) -> None:
        t = frame / self.fps
        by_hand = abs(t - self._t) >= 1.0 / self.fps
        if by_hand:  # moved by hand: playback goes on from here
            self._t = t
        self.scene.show(t)
        self.readout.content = self._readout(frame)
        now = time.monotonic()
        if by_hand or not self._playing.is_set() or now - self._timeline_shown >= TIMELINE_PERIOD:
            self.timeline.content = self._timeline(t)
            self._timeline_shown = now
        if self.follow.value:
            pelvis = self.scene.pelvis(t)
            delta = (pelvis - self._last_pelvis) * [1.0, 1.0, 0.0]
            for client in self.server.get_clients().values():
                with client.atomic():
                    client.camera.look_at = client.camera.look_at + delta
                    client.camera.position = client.camera.position + delta
            self._last_pelvis = pelvis
        else:
            self._last_pelvis = self.scene.pelvis(t)

    def _play_loop(self) -> None:
        clock = time.perf_counter()
        while not self._stop.is_set():
            now = time.perf_counter()
            elapsed, clock = now - clock, now
            if self._playing.is_set():
                self._t = (self._t + elapsed * float(self.speed.value)) % (self.duration + 1.0 / self.fps)
                frame = min(int(self._t * self.fps), self.num_frames - 1)
                if frame != int(self.frame.value):
                    self.frame.value = frame
            self._stop.wait(TICK)

    # ---- joint plots --------------------------------------------------------------------------
    def _selected_run(self) -> Run:
        return next(r for r in self.runs if r.name == self.plot_run.value)

    @staticmethod
    def _joint_choices(run: Run) -> tuple[str, ...]:
        robot = run.robot
        return tuple(j for j in robot.actuated_names if j in run.motion.joint_names)

    def _busiest_joint(self, run: Run) -> str:
        """The arm joint that moves most (else any joint): the plot shown first."""
        joints = self._joint_choices(run)
        arms = [j for j in joints if j in run.robot.spec.arm_joints]
        for pool in (arms, list(joints)):
            if pool:
                q = np.stack([run.motion.column(j) for j in pool], axis=1)
                if np.ptp(q, axis=0).max() > np.radians(1.0) or pool is not arms:
                    return pool[int(np.argmax(np.ptp(q, axis=0)))]
        return joints[0]

    def _plot_run_changed(self) -> None:
        run = self._selected_run()
        self.plot_joint.options = self._joint_choices(run)
        self.plot_joint.value = self._busiest_joint(run)
        self._replot()

    def _replot(self) -> None:
        data, series = self._position_plot()
        self.position_plot.data, self.position_plot.series = data, series
        data, series = self._velocity_plot()
        self.velocity_plot.data, self.velocity_plot.series = data, series

    def _series(self, run: Run) -> tuple[np.ndarray, np.ndarray, int]:
        joint = str(self.plot_joint.value)
        robot = run.robot
        index = robot.index(joint) if joint in robot.joint_names else 0
        t = np.arange(run.motion.num_frames) / run.motion.fps
        return t, run.motion.column(robot.joint_names[index]), index

    def _position_plot(self) -> tuple[tuple[np.ndarray, ...], tuple[dict, ...]]:
        run = self._selected_run()
        robot = run.robot
        t, q, k = self._series(run)
        ones = np.ones_like(t)
        data = (t, np.degrees(q), np.degrees(robot.lower[k]) * ones, np.degrees(robot.upper[k]) * ones)
        series = (
            {"label": "time [s]"},
            {"label": "position [deg]", "stroke": "#2b6cb0", "width": 2},
            {"label": "lower limit", "stroke": "#c53030", "dash": [6, 4]},
            {"label": "upper limit", "stroke": "#c53030", "dash": [6, 4]},
        )
        return data, series

    def _velocity_plot(self) -> tuple[tuple[np.ndarray, ...], tuple[dict, ...]]:
        run = self._selected_run()
        robot = run.robot
        t, q, k = self._series(run)
        v = np.gradient(q, 1.0 / run.motion.fps) if len(q) > 1 else np.zeros_like(q)
        ones = np.ones_like(t)
        limit = np.degrees(robot.velocity[k])
        data = (t, np.degrees(v), limit * ones, -limit * ones)
        series = (
            {"label": "time [s]"},
            {"label": "velocity [deg/s]", "stroke": "#2f855a", "width": 2},
            {"label": "+limit", "stroke": "#c53030", "dash": [6, 4]},
            {"label": "-limit", "stroke": "#c53030", "dash": [6, 4]},
        )
        return data, series

    # ---- lifetime -----------------------------------------------------------------------------
    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=2)
        with contextlib.redirect_stdout(io.StringIO()):  # viser says "Server stopped"
            self.server.stop()

    def __enter__(self) -> Viewer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def export_html(runs: list[Run], path: Path | str) -> Path:
    """Write a single self-contained HTML page that plays ``runs`` in any browser, offline.

    The page is viser's client with a recording of the 3D scene embedded (its own play / pause /
    scrub bar); it needs nothing else, Harmon included. Written through a temporary file.
    """
    import socket

    path = Path(path)
    if path.suffix.lower() not in (".html", ".htm"):
        raise InputError(str(path), "the export must be an .html file")
    with socket.socket() as probe:  # a free loopback port for the recording server
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    viewer = Viewer(runs, host="127.0.0.1", port=port)
    try:
        viewer._playing.clear()
        serializer = viewer.server.get_scene_serializer()
        for frame in range(viewer.num_frames):
            viewer.scene.show(frame / viewer.fps)
            serializer.insert_sleep(1.0 / viewer.fps)
        page = serializer.as_html()
    finally:
        viewer.close()
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(page, encoding="utf-8")
    tmp.replace(path)
    return path
