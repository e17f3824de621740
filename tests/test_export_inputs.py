"""What an export reads: a motion folder or file, a batch output, the simulated motion."""

from __future__ import annotations

import pytest

from harmon.errors import InputError
from harmon.export.inputs import export_inputs
from harmon.io.motion_file import save_robot_motion
from tests.export_cases import batch_output, motion_folder, turning_wave


@pytest.fixture(scope="module")
def motion():
    return turning_wave(seconds=0.4)


def test_a_folder_and_its_motion_file_are_one_clip_named_after_the_folder(tmp_path, motion):
    folder = motion_folder(tmp_path / "wave", motion)
    for given in (folder, folder / "motion.npz"):
        inputs = export_inputs(given)
        assert not inputs.dataset and [c.name for c in inputs.clips] == ["wave"]
        assert inputs.clips[0].motion == folder / "motion.npz"
    save_robot_motion(motion, tmp_path / "jump.npz")
    assert export_inputs(tmp_path / "jump.npz").clips[0].name == "jump"


def test_the_simulated_motion_is_found_from_the_folder_or_its_execute_folder(tmp_path, motion):
    folder = motion_folder(tmp_path / "wave", motion)
    with pytest.raises(InputError, match="no simulated motion; run harmon execute"):
        export_inputs(folder, "sim")
    sim = motion_folder(folder / "execute" / "sim", motion)
    for given in (folder, folder / "execute", folder / "motion.npz"):
        clip = export_inputs(given, "sim").clips[0]
        assert clip.motion == sim / "motion.npz" and clip.name == "wave"


def test_a_batch_lists_its_finished_motions_in_order_and_says_why_others_are_left(tmp_path, motion):
    batch = batch_output(tmp_path / "b", {"x/one": motion, "two": motion}, failed=("three",))
    inputs = export_inputs(batch)
    assert inputs.dataset and [c.name for c in inputs.clips] == ["x__one", "two"]
    assert inputs.skipped == (("/data/three.bvh", "its retargeting failed: the BVH skeleton has no hips"),)
    assert [c.name for c in export_inputs(batch / "index.jsonl").clips] == ["x__one", "two"]
    sim = export_inputs(tmp_path / "b", "motion")
    assert len(sim.clips) == 2
    with pytest.raises(InputError, match="lists no motion to export; e.g. /data/x/one.bvh: .*no simulated motion"):
        export_inputs(batch, "sim")


def test_a_path_that_is_nothing_is_refused(tmp_path):
    with pytest.raises(InputError, match="no such motion folder, motion file or batch output"):
        export_inputs(tmp_path / "missing")
