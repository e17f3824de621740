"""render_motion writes a decodable video, the labelled grid and the single frames, losing nothing."""

from __future__ import annotations

import json

import imageio.v2 as imageio
import numpy as np
import pytest
from PIL import Image

from harmon.errors import InputError, UnknownNameError
from harmon.io.motion_file import save_robot_motion
from harmon.render.grid import GAP, caption_height, grid_layout, tile_origin
from harmon.render.outputs import render_motion, render_to_folder
from harmon.render.scene import MotionRenderer

SIZE = 96


@pytest.fixture(scope="module")
def renderer(robot):
    with MotionRenderer(robot, size=SIZE) as r:
        yield r


def _wave(robot, frames=25, fps=20.0):
    t = np.arange(frames) / fps
    q = np.zeros((frames, len(robot.joint_names)))
    q[:, robot.index("left_shoulder_roll_joint")] = 0.4
    q[:, robot.index("right_shoulder_roll_joint")] = -0.4
    q[:, robot.index("right_shoulder_pitch_joint")] = -2.0 * t / t[-1]
    root = np.tile([0.0, 0.0, 0.923], (frames, 1))
    return robot.make_motion(fps, q, root, np.tile([1.0, 0, 0, 0], (frames, 1)))


def _red(image):
    r, g, b = (image[..., k].astype(int) for k in range(3))
    return (r > 150) & (g < 90) & (b < 90)


def test_render_files_frames_grid_and_video(robot, renderer, tmp_path):
    motion = _wave(robot)  # 25 frames at 20 fps: 1.2 s
    done = []
    result = render_motion(
        motion,
        tmp_path,
        robot=robot,
        frames=4,
        size=SIZE,
        fps=30.0,
        renderer=renderer,
        progress=lambda d, n: done.append((d, n)),
        sampling="equal",
    )
    assert result.frame_indices == (0, 8, 16, 24)
    assert [p.name for p in result.frames] == ["frame_00.png", "frame_01.png", "frame_02.png", "frame_03.png"]
    assert all(p.parent == tmp_path / "frames" and p.is_file() for p in result.frames)
    rows, cols = grid_layout(4)
    grid = np.asarray(Image.open(result.grid).convert("RGB"))
    band = grid.shape[0] - (rows * SIZE + (rows - 1) * GAP)  # the caption, wrapped on a small grid
    assert grid.shape[1] == cols * SIZE + (cols - 1) * GAP and band % caption_height(SIZE) == 0 and band > 0
    caption = grid[-band:].astype(int).sum(axis=2)
    assert (caption < 300).sum() > 20  # dark caption text under the tiles
    for k in range(4):
        top, left = tile_origin(k, 4, (SIZE, SIZE))
        corner = _red(grid[top : top + SIZE // 4, left + SIZE // 2 : left + SIZE])
        assert corner.sum() > 10, f"no red index in tile {k}"
        single = np.asarray(Image.open(result.frames[k]).convert("RGB"))
        assert np.array_equal(single, grid[top : top + SIZE, left : left + SIZE])
    assert result.video_frames == 37  # floor(1.2 s * 30) + 1
    reader = imageio.get_reader(result.video, format="ffmpeg")
    assert reader.get_meta_data()["codec"] == "h264"
    decoded = list(reader.iter_data())
    reader.close()
    assert len(decoded) == 37 and decoded[0].shape == (SIZE, SIZE, 3)
    assert decoded[0].std() > 10
    assert done[-1] == (37, 37)  # the sampled frames fall on video frames: drawn once
    info = json.loads((tmp_path / "render.json").read_text())
    assert [f["motion_frame"] for f in info["frames"]] == [0, 8, 16, 24]
    assert info["frames"][3]["time"] == pytest.approx(1.2)
    assert info["video_frames"] == 37 and info["view"] == "front" and info["camera"] == "fixed"
    assert info["sampling"] == "equal" and info["frames"][0]["reason"] == "even spacing"
    assert set(result.seconds) >= {"build", "frames", "video", "total"}


def test_without_video_only_the_frames(robot, renderer, tmp_path):
    result = render_motion(
        _wave(robot, frames=5), tmp_path, robot=robot, frames=1, size=SIZE, video=False, renderer=renderer
    )
    assert result.video is None and result.video_frames == 0
    assert not (tmp_path / "video.mp4").exists()
    assert result.frame_indices == (4,)  # one frame where the action is: the arm highest, at the end


@pytest.mark.parametrize(
    ("options", "error", "match"),
    [
        ({"frames": 0}, InputError, "at least one"),
        ({"size": 8}, InputError, "between"),
        ({"view": "top"}, UnknownNameError, "view"),
        ({"fps": 1000.0}, InputError, "frame rate"),
    ],
)
def test_bad_options_are_refused_before_anything_is_written(robot, tmp_path, options, error, match):
    out = tmp_path / "out"
    with pytest.raises(error, match=match):
        render_motion(_wave(robot, frames=3), out, robot=robot, **options)
    assert not out.exists()


def test_rendering_into_the_motion_folder_keeps_the_motion(robot, renderer, tmp_path):
    motion = _wave(robot, frames=6)
    folder = tmp_path / "run"
    folder.mkdir()
    save_robot_motion(motion, folder / "motion.npz")
    (folder / "report.json").write_text("{}")
    stale = folder / "frames"
    stale.mkdir()
    (stale / "frame_07.png").write_bytes(b"old")
    result = render_to_folder(motion, folder, robot=robot, frames=2, size=SIZE, renderer=renderer)
    assert (folder / "motion.npz").is_file() and (folder / "report.json").read_text() == "{}"
    assert sorted(p.name for p in (folder / "frames").iterdir()) == ["frame_00.png", "frame_01.png"]
    assert result.grid == folder / "frames.png" and result.video == folder / "video.mp4"
    assert result.video.is_file()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]  # no temporary folder left


def test_a_new_folder_appears_whole(robot, renderer, tmp_path):
    out = tmp_path / "new" / "render"
    result = render_to_folder(
        _wave(robot, frames=4), out, robot=robot, frames=2, size=SIZE, renderer=renderer, video=False
    )
    assert result.out_dir == out and all(p.is_file() for p in result.frames)
    assert sorted(p.name for p in (tmp_path / "new").iterdir()) == ["render"]
