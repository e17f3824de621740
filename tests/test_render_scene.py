"""Rendered frames show the whole robot on the floor, its red left arm on the image's right."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import InputError
from harmon.render.scene import MotionRenderer
from harmon.types import HumanMotion

SIZE = 160
STAND_Z = 0.923  # [m] base_link height with the soles on the floor


@pytest.fixture(scope="module")
def renderer(robot):
    with MotionRenderer(robot, size=SIZE) as r:
        yield r


def _motion(robot, frames=1, arms_out=0.5, raise_arms=0.0, root=None):
    q = np.zeros((frames, len(robot.joint_names)))
    q[:, robot.index("left_shoulder_roll_joint")] = arms_out
    q[:, robot.index("right_shoulder_roll_joint")] = -arms_out
    q[:, robot.index("left_shoulder_pitch_joint")] = -raise_arms
    q[:, robot.index("right_shoulder_pitch_joint")] = -raise_arms
    root = np.tile([0.0, 0.0, STAND_Z], (frames, 1)) if root is None else root
    return robot.make_motion(30.0, q, root, np.tile([1.0, 0, 0, 0], (frames, 1)))


def red(image):
    r, g, b = (image[..., k].astype(int) for k in range(3))
    return (r > 110) & (r > 2 * g) & (r > 2 * b)


def green(image):
    r, g, b = (image[..., k].astype(int) for k in range(3))
    return (g > 90) & (g > 1.6 * r) & (g > 1.6 * b)


def test_front_view_left_arm_red_on_the_right_right_arm_green_on_the_left(robot, renderer):
    image = renderer.render_frame(_motion(robot), 0, view="front")
    assert image.shape == (SIZE, SIZE, 3) and image.dtype == np.uint8
    assert image.std() > 20  # not blank
    half = SIZE // 2
    r, g = red(image), green(image)
    assert r.sum() > 40 and g.sum() > 40
    assert r[:, half:].sum() > 0.95 * r.sum()
    assert g[:, :half].sum() > 0.95 * g.sum()


def test_side_view_shows_the_left_arm_nearest(robot, renderer):
    image = renderer.render_frame(_motion(robot, arms_out=0.1), 0, view="side")
    assert red(image).sum() > 2 * green(image).sum()


def test_background_is_light_and_plain_above_the_horizon(robot, renderer):
    image = renderer.render_frame(_motion(robot), 0)
    corner = image[:8, :8].reshape(-1, 3).astype(int)
    assert corner.min() > 200 and np.ptp(corner, axis=0).max() < 4


def test_arms_raised_above_the_head_stay_in_frame(robot, renderer):
    motion = _motion(robot, frames=2, arms_out=0.2, raise_arms=np.array([0.0, 2.8]))
    track = renderer.camera_track(motion)
    raised = renderer.render_frame(motion, 1, track=track)
    arms = red(raised) | green(raised)
    rows = np.flatnonzero(arms.any(axis=1))
    assert rows.min() > 2  # the raised hands do not touch the top edge
    assert rows.min() < 0.3 * SIZE  # and they are high up on the image


def test_camera_follows_the_pelvis(robot, renderer):
    frames = 90  # 3 s walking 1.5 m sideways
    root = np.column_stack([np.zeros(frames), np.linspace(0.0, 1.5, frames), np.full(frames, STAND_Z)])
    motion = _motion(robot, frames=frames, root=root)
    track = renderer.camera_track(motion)
    for k in (0, frames - 1):
        image = renderer.render_frame(motion, k, track=track)
        cols = np.flatnonzero((red(image) | green(image)).any(axis=0))
        centre = 0.5 * (cols.min() + cols.max())
        assert abs(centre - SIZE / 2) < 0.05 * SIZE
    assert np.ptp(track.lookat[:, 2]) == 0.0  # fixed height


def test_human_figure_stands_on_the_image_left(robot, renderer):
    motion = _motion(robot)
    joints = np.zeros((1, 22, 3))
    joints[0, :, 2] = np.linspace(0.1, 1.5, 22)  # a vertical stick at the origin
    human = HumanMotion(joints=joints, fps=30.0)
    image = renderer.render_frame(motion, 0, human=human)
    r, g, b = (image[..., k].astype(int) for k in range(3))
    blue = (b > 150) & (b > r + 40) & (b > g + 20)
    assert blue.sum() > 20
    assert blue[:, : SIZE // 2].sum() > 0.95 * blue.sum()


def test_motion_of_another_robot_is_refused(robot, renderer):
    motion = _motion(robot)
    other = type(motion)(**{**motion.__dict__, "robot": "gr1t2"})
    with pytest.raises(InputError, match="gr1t2"):
        renderer.render_frame(other, 0)


RENDER_ONE_FRAME = (
    "import numpy as np\n"
    "from harmon.robots import load_robot\n"
    "from harmon.render import MotionRenderer\n"
    "r = load_robot('gr1t1')\n"
    "m = r.make_motion(30, np.zeros((1, len(r.joint_names))), [[0, 0, 0.923]], [[1.0, 0, 0, 0]])\n"
    "with MotionRenderer(r, size=48) as mr:\n"
    "    print(float(mr.render_frame(m, 0).std()))\n"
)


def _rendered_contrast(script: str, gl: str | None) -> float:
    """The grey-level spread of one frame rendered in a fresh process with ``MUJOCO_GL=gl`` (None: unset)."""
    import os
    import subprocess
    import sys

    env = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "PYOPENGL_PLATFORM", "DISPLAY")}
    if gl is not None:
        env["MUJOCO_GL"] = gl
    done = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return float(done.stdout.strip().splitlines()[-1])


def test_renders_offscreen_even_when_mujoco_was_imported_first_without_mujoco_gl():
    # importing MuJoCo first, with MUJOCO_GL unset, picks the windowed backend
    assert _rendered_contrast("import mujoco\n" + RENDER_ONE_FRAME, None) > 10


def test_a_blank_mujoco_gl_renders_offscreen():
    """``MUJOCO_GL=`` (exported empty by a shell profile) counts as unset: EGL, not the windowed backend."""
    assert _rendered_contrast(RENDER_ONE_FRAME, " ") > 10


def test_follow_heading_keeps_the_front_view_after_a_quarter_turn(robot, renderer):
    frames = 60  # turning 90° to the left over 2 s
    yaw = np.linspace(0.0, np.pi / 2, frames)
    quat = np.column_stack([np.cos(yaw / 2), np.zeros(frames), np.zeros(frames), np.sin(yaw / 2)])
    motion = _motion(robot, frames=frames)
    motion = type(motion)(**{**motion.__dict__, "root_quat": quat})
    fixed = renderer.camera_track(motion)
    turning = renderer.camera_track(motion, camera="follow-heading")
    assert np.cos(np.radians(fixed.at(2.0).azimuth - 180.0)) == pytest.approx(1.0)
    assert np.cos(np.radians(turning.at(0.0).azimuth - 180.0)) > np.cos(np.radians(2.0))
    assert turning.azimuths[-1] - turning.azimuths[0] == pytest.approx(90.0, abs=15.0)  # smoothed at the ends
    image = renderer.render_frame(motion, frames - 1, track=turning)
    r, g = red(image), green(image)
    assert r[:, SIZE // 2 :].sum() > 0.9 * r.sum() and g[:, : SIZE // 2].sum() > 0.9 * g.sum()
    side_on = renderer.render_frame(motion, frames - 1, track=fixed)  # the fixed camera sees its right side
    assert green(side_on).sum() > 2 * red(side_on).sum()
