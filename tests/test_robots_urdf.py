"""A user's URDF as vendors ship it: a floating joint first, package:// and relative mesh paths;
models and caches keyed by content, not by name."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from harmon.robots import SpecError, load_robot
from harmon.robots.registry import SPEC_DIR
from harmon.robots.urdf import fourier_urdf

SOURCE = fourier_urdf("gr1t1_fourier_hand_6dof")
ASSETS = SOURCE.parents[1]  # .../assets holding urdf/ and meshes/
FLOATING = '<link name="world"/><joint name="floating_base_joint" type="floating"><parent link="world"/><child link="base_link"/></joint>'


def _robot_folder(tmp_path: Path, meshes: str, floating: bool, name: str = "vendor_gr1") -> Path:
    """tmp_path/robot/{urdf/robot.urdf, spec.toml}: the GR1T1 URDF with its mesh paths rewritten."""
    folder = tmp_path / "robot"
    (folder / "urdf").mkdir(parents=True)
    text = SOURCE.read_text()
    if meshes == "package":
        text = text.replace('filename="../meshes/', 'filename="package://assets/meshes/')
    elif meshes == "absolute":  # absolute paths, as a user's own files may have them
        text = re.sub(r'filename="\.\./meshes/', f'filename="{ASSETS / "meshes"}/', text)
    if floating:
        text = text.replace('<link name="base_link">', FLOATING + '<link name="base_link">', 1)
    (folder / "urdf" / "robot.urdf").write_text(text)
    spec = (SPEC_DIR / "gr1t1.toml").read_text().replace('name = "gr1t1"', f'name = "{name}"')
    spec = spec.replace('description = "gr1t1_fourier_hand_6dof"', 'urdf = "urdf/robot.urdf"')
    if meshes == "package":
        spec = spec.replace('root_frame = "base_link"', f'root_frame = "base_link"\npackage_dirs = ["{ASSETS.parent}"]')
    (folder / "spec.toml").write_text(spec)
    return folder / "spec.toml"


def test_a_urdf_starting_with_a_floating_joint_loads_with_harmons_own_free_flyer(tmp_path):
    robot = load_robot(str(_robot_folder(tmp_path, "package", floating=True)))
    reference = load_robot("gr1t1")
    assert robot.joint_names == reference.joint_names  # the floating joint is not a robot joint
    assert robot.model.nq == reference.model.nq == 7 + 54
    q = robot.to_q(np.zeros(3), np.array([1.0, 0, 0, 0]), robot.t_pose_joint_pos())
    frames = list(robot.spec.keypoints.values())
    assert np.allclose(robot.frame_placements(q, frames)[0], reference.frame_placements(q, frames)[0])


def test_package_uris_resolve_through_the_specs_package_dirs_and_meshes_render(tmp_path):
    from harmon.robots.mujoco_model import build_model

    robot = load_robot(str(_robot_folder(tmp_path, "package", floating=True, name="pkg_gr1")))
    assert "package://" not in robot.urdf_text
    model = build_model(robot, triangles=2000)
    assert model.nmesh > 50 and model.nq == 7 + 54


def test_package_uris_resolve_from_the_urdfs_parent_folders_without_package_dirs(tmp_path):
    spec = _robot_folder(tmp_path, "package", floating=False, name="parents_gr1")
    spec.write_text(re.sub(r"package_dirs = .*\n", "", spec.read_text()))
    (tmp_path / "robot" / "assets").symlink_to(ASSETS, target_is_directory=True)  # robot/assets/meshes/...
    assert "package://" not in load_robot(str(spec)).urdf_text


def test_a_missing_mesh_is_one_line_naming_it(tmp_path):
    spec = _robot_folder(tmp_path, "package", floating=False, name="nomesh_gr1")
    spec.write_text(re.sub(r"package_dirs = .*\n", "", spec.read_text()))
    with pytest.raises(SpecError) as info:
        load_robot(str(spec))
    assert "package://assets/meshes/" in str(info.value) and "\n" not in str(info.value)


def test_models_are_keyed_by_content_not_by_name(tmp_path):
    first = _robot_folder(tmp_path / "a", "absolute", floating=False, name="same_name")
    second = _robot_folder(tmp_path / "b", "absolute", floating=False, name="same_name")
    urdf = second.parent / "urdf" / "robot.urdf"
    text = urdf.read_text()
    assert '<limit lower="-0.09" upper="1.92"' in text
    urdf.write_text(text.replace('<limit lower="-0.09" upper="1.92"', '<limit lower="-0.09" upper="1.5"', 1))
    a, b = load_robot(str(first)), load_robot(str(second))
    assert a.spec.name == b.spec.name == "same_name"
    assert a.identity != b.identity and a is not b
    assert load_robot(str(first)) is a  # the same content: the same cached model
    assert b.upper[b.index("left_knee_pitch_joint")] == pytest.approx(1.5)
