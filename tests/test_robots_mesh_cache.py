"""Reduced render meshes come back from the disk cache: same model, no reduction, nothing broken."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.robots import mesh_cache, mujoco_model


def test_a_second_build_reads_the_cache_and_gives_the_same_meshes(robot, tmp_path, monkeypatch):
    monkeypatch.setenv("HARMON_CACHE", str(tmp_path))
    first = mujoco_model.build_model(robot, scene=False)
    assert len(list(tmp_path.glob("meshes-*.npz"))) == 1

    def no_reduction(*args, **kwargs):
        raise AssertionError("the meshes were reduced again")

    monkeypatch.setattr(mujoco_model, "simplified_mesh", no_reduction)
    again = mujoco_model.build_model(robot, scene=False)
    assert int(again.mesh_facenum.sum()) == int(first.mesh_facenum.sum())
    assert np.array_equal(again.mesh_vert, first.mesh_vert) and np.array_equal(again.mesh_face, first.mesh_face)


def test_a_broken_cache_file_is_rebuilt_and_off_writes_nothing(robot, tmp_path, monkeypatch):
    monkeypatch.setenv("HARMON_CACHE", str(tmp_path))
    mujoco_model.build_model(robot, scene=False)
    (cached,) = tmp_path.glob("meshes-*.npz")
    cached.write_bytes(b"not a zip file")
    model = mujoco_model.build_model(robot, scene=False)
    assert model.mesh_facenum.sum() < 100_000 and cached.stat().st_size > 1000
    monkeypatch.setenv("HARMON_CACHE", "off")
    assert mesh_cache.cache_dir() is None and mesh_cache.load_meshes(cached.stem[len("meshes-") :], 1) is None
    mesh_cache.save_meshes("k", [(np.zeros((3, 3)), np.zeros((1, 3)))])  # nowhere to write: no error


def test_the_key_changes_with_the_files_and_the_settings(tmp_path):
    a = tmp_path / "a.stl"
    a.write_bytes(b"x" * 10)
    key = mesh_cache.mesh_key([str(a)], (100, 4, 3.0))
    assert key != mesh_cache.mesh_key([str(a)], (200, 4, 3.0))
    a.write_bytes(b"x" * 11)
    assert key != mesh_cache.mesh_key([str(a)], (100, 4, 3.0))
    with pytest.raises(FileNotFoundError):
        mesh_cache.mesh_key([str(tmp_path / "missing.stl")], ())
