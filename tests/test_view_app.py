"""The viewer's server side: playback state, readout, timeline, joint plots against the URDF limits."""

from __future__ import annotations

import json

import numpy as np
import pytest

pytest.importorskip("viser", reason="viser not installed (pip install -e '.[view]')")

from harmon.io.motion_file import save_robot_motion
from harmon.view.app import Viewer
from harmon.view.runs import load_runs
from tests.browser import free_port


@pytest.fixture
def folders(robot, tmp_path):
    out = []
    for name, frames in (("a", 31), ("b", 61)):
        folder = tmp_path / name
        folder.mkdir()
        q = np.zeros((frames, len(robot.joint_names)))
        q[:, robot.index("right_elbow_pitch_joint")] = np.linspace(0.0, -1.0, frames)
        root = np.tile([0.0, 0.0, 0.923], (frames, 1))
        save_robot_motion(
            robot.make_motion(30.0, q, root, np.tile([1.0, 0, 0, 0], (frames, 1)), text="t"), folder / "motion.npz"
        )
        plan = {"plan": {"actions": [{"kind": "raise", "start": 0.2, "end": 0.8}]}}
        (folder / "plan.json").write_text(json.dumps(plan))
        out.append(folder)
    return out


def test_runs_share_one_clock_and_the_plots_show_the_limits(robot, folders):
    with Viewer(load_runs(folders), port=free_port()) as viewer:
        assert viewer.url.startswith("http://127.0.0.1:")
        assert viewer.num_frames == 61 and int(viewer.frame.max) == 60  # the longer run sets the length
        viewer._toggle()  # pause
        assert viewer.play.label == "Play"
        viewer.frame.value = 45
        assert "frame 45 / 60" in viewer.readout.content and "1.50 s" in viewer.readout.content
        shown = [node.shown for node in viewer.scene.nodes]
        assert shown == [30, 45]  # the shorter run holds its last frame
        assert viewer.plot_joint.value == "right_elbow_pitch_joint"  # the arm joint that moves
        _, q, lower, upper = viewer.position_plot.data
        k = robot.index("right_elbow_pitch_joint")
        assert q[-1] == pytest.approx(np.degrees(-1.0)) and lower[0] == pytest.approx(np.degrees(robot.lower[k]))
        assert upper[0] == pytest.approx(np.degrees(robot.upper[k]))
        _, v, plus, minus = viewer.velocity_plot.data
        assert v[5] == pytest.approx(np.degrees(-1.0) / 1.0, rel=1e-6)  # 1 rad over 1 s
        assert plus[0] == pytest.approx(np.degrees(robot.velocity[k])) and minus[0] == -plus[0]
        assert "raise" in viewer.timeline.content
        viewer.plot_run.value = "b"
        assert len(viewer.position_plot.data[0]) == 61
