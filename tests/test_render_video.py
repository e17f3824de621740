"""Motions resample to the video rate and videos decode with the expected frames."""

from __future__ import annotations

import imageio.v2 as imageio
import numpy as np
import pytest

from harmon.errors import InputError
from harmon.render.video import EncoderError, resample_motion, video_times, write_video


def _turning_motion(robot, frames: int = 21, fps: float = 20.0):
    t = np.arange(frames) / fps
    q = np.zeros((frames, len(robot.joint_names)))
    q[:, robot.index("left_elbow_pitch_joint")] = -t  # -1 rad at t = 1 s
    yaw = np.pi / 2 * t
    quat = np.column_stack([np.cos(yaw / 2), 0 * t, 0 * t, np.sin(yaw / 2)])
    root = np.column_stack([t, 0 * t, 0.9 + 0 * t])
    return robot.make_motion(fps, q, root, quat)


def test_video_times_cover_the_motion():
    assert len(video_times(6.0, 30.0)) == 181
    assert len(video_times(1.0 - 1e-9, 30.0)) == 31
    assert video_times(0.0, 30.0).tolist() == [0.0]


def test_resampled_motion_keeps_the_trajectory(robot):
    motion = _turning_motion(robot)  # 1 s at 20 fps
    video = resample_motion(motion, 30.0)
    assert video.fps == 30.0 and video.num_frames == 31
    elbow = video.column("left_elbow_pitch_joint")
    assert np.degrees(elbow[15]) == pytest.approx(np.degrees(-0.5), abs=1e-6)
    assert video.root_pos[-1] == pytest.approx(motion.root_pos[-1])
    half_yaw = 2 * np.arctan2(video.root_quat[15, 3], video.root_quat[15, 0])
    assert np.degrees(half_yaw) == pytest.approx(45.0, abs=1e-6)
    assert np.allclose(np.linalg.norm(video.root_quat, axis=1), 1.0)


def test_frame_rate_out_of_range_is_an_input_error(robot):
    with pytest.raises(InputError, match="frame rate"):
        resample_motion(_turning_motion(robot), 0.0)


def test_written_video_is_h264_with_every_frame(tmp_path):
    frames = [np.full((96, 96, 3), (k * 20, 100, 200 - k * 20), np.uint8) for k in range(10)]
    path = tmp_path / "v.mp4"
    assert write_video(path, iter(frames), 25.0, (96, 96)) == 10
    reader = imageio.get_reader(path, format="ffmpeg")
    meta = reader.get_meta_data()
    decoded = list(reader.iter_data())
    reader.close()
    assert meta["codec"] == "h264" and meta["pix_fmt"].startswith("yuv420p") and meta["fps"] == 25.0
    assert len(decoded) == 10
    assert np.abs(decoded[5].astype(int) - frames[5]).mean() < 6


def test_odd_sized_frames_are_padded_to_even_sides(tmp_path):
    path = tmp_path / "odd.mp4"
    assert write_video(path, iter([np.zeros((33, 33, 3), np.uint8)] * 3), 10.0, (33, 33)) == 3
    reader = imageio.get_reader(path, format="ffmpeg")
    assert next(iter(reader.iter_data())).shape == (34, 34, 3)
    reader.close()


def test_an_encoder_failure_is_one_error_naming_the_file_and_ffmpegs_reason(tmp_path):
    path = tmp_path / "missing-folder" / "v.mp4"
    with pytest.raises(EncoderError) as caught:
        write_video(path, iter([np.zeros((32, 32, 3), np.uint8)] * 5), 10.0, (32, 32))
    assert caught.value.returncode != 0 and str(path) in str(caught.value) and "\n" not in str(caught.value)
    assert "No such file or directory" in caught.value.log


def test_stopping_mid_video_kills_ffmpeg_silently(tmp_path, capfd):
    """Ctrl-C while frames are being sent: ffmpeg is gone and printed nothing about a cut frame."""

    def frames():
        yield from [np.zeros((480, 480, 3), np.uint8)] * 3
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        write_video(tmp_path / "v.mp4", frames(), 25.0, (480, 480))
    assert capfd.readouterr().err == ""
