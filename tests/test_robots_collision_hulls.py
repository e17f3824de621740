"""Collision meshes replaced by their cached convex hulls give the same self-collision findings."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

from harmon.robots.collision_hulls import read_stl, with_hulls, write_stl


def test_stl_round_trip_binary_and_ascii(tmp_path):
    vertices = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    faces = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    write_stl(tmp_path / "t.stl", vertices, faces)
    assert np.allclose(read_stl(tmp_path / "t.stl"), vertices[faces].reshape(-1, 3))
    facets = "".join(
        "facet normal 0 0 0\nouter loop\n"
        + "".join(f"vertex {x} {y} {z}\n" for x, y, z in vertices[f])
        + "endloop\nendfacet\n"
        for f in faces
    )
    (tmp_path / "a.stl").write_text(f"solid t\n{facets}endsolid t\n")
    assert np.allclose(read_stl(tmp_path / "a.stl"), vertices[faces].reshape(-1, 3))


def test_only_collision_meshes_become_small_hulls(robot, tmp_path, monkeypatch):
    monkeypatch.setenv("HARMON_CACHE", str(tmp_path))
    text = with_hulls(robot.urdf_text)
    root = ET.fromstring(text)
    collision = [m.attrib["filename"] for c in root.iter("collision") for m in c.iter("mesh")]
    visual = [m.attrib["filename"] for v in root.iter("visual") for m in v.iter("mesh")]
    assert collision and all(f.startswith(str(tmp_path)) for f in collision)
    assert visual and not any(f.startswith(str(tmp_path)) for f in visual)
    triangles = sum(len(read_stl(f)) // 3 for f in collision)
    assert triangles < 100_000  # the GR1's collision meshes hold about 314k triangles
    assert with_hulls(robot.urdf_text) == text  # the second time from the cache


def test_findings_with_hulls_equal_findings_without(robot, tmp_path, monkeypatch):
    from harmon.robots.self_collision import SelfCollisionModel

    q = robot.to_q(np.array([0.0, 0.0, 0.95]), np.array([1.0, 0.0, 0.0, 0.0]), robot.neutral_joint_pos())
    rng = np.random.default_rng(0)
    lows, highs = robot.lower, robot.upper
    qs = [q]
    for _ in range(40):  # random poses with arms and hands anywhere in their limits
        pose = q.copy()
        pose[7:] = rng.uniform(lows, highs)
        qs.append(pose)
    monkeypatch.setenv("HARMON_CACHE", "off")
    plain = SelfCollisionModel(robot)
    monkeypatch.setenv("HARMON_CACHE", str(tmp_path))
    hulls = SelfCollisionModel(robot)
    assert np.array_equal(plain.active, hulls.active)
    for pose in qs:
        hit_a, depth_a = plain.collide(pose, plain.active)
        hit_b, depth_b = hulls.collide(pose, hulls.active)
        assert np.array_equal(hit_a, hit_b)
        assert np.allclose(depth_a, depth_b, atol=1e-5)
