"""``harmon robot init``: a spec read from a URDF works as it is, on a robot unlike the GR1 (the G1)."""

from __future__ import annotations

import tomllib
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from harmon.cli import main
from harmon.robots import load_robot
from harmon.robots.registry import SPEC_DIR
from harmon.robots.urdf import fourier_urdf


def test_the_g1_spec_from_init_loads_and_reads_the_body_right(g1_spec):
    robot = load_robot(str(g1_spec))
    groups = {g: len(j) for g, j in robot.spec.groups.items()}
    assert groups == {"legs": 12, "waist": 3, "head": 0, "left_arm": 7, "right_arm": 7, "left_hand": 7, "right_hand": 7}
    assert robot.spec.root_frame == "pelvis" and robot.spec.keypoints["left_foot"] == "left_ankle_roll_link"
    assert robot.spec.retarget_frames["l_elbow"] == "left_elbow_link"
    assert robot.spec.editing.head_cues == "none"
    # Dex3: three fingers, mirrored closing directions, the thumb's first joint turns it
    assert robot.spec.finger_roles("left") == robot.spec.finger_roles("right") == ("thumb", "index", "middle")
    assert robot.spec.finger("left", "index")[0].close == -1 and robot.spec.finger("right", "index")[0].close == 1
    assert robot.spec.hands["left"].thumb_rotation.joint == "left_hand_thumb_0_joint"
    # the sole: four 5 mm spheres 3 cm under the ankle, 17 cm apart along x
    assert robot.spec.sole.offset == pytest.approx(0.035) and robot.spec.sole.half_length == pytest.approx(0.085)


def test_the_g1_t_pose_holds_both_arms_straight_out_and_the_head_is_at_head_height(g1_spec):
    robot = load_robot(str(g1_spec))
    frames = [robot.spec.retarget_frames[k] for k in ("l_shoulder", "l_wrist", "r_shoulder", "r_wrist")]
    frames += [robot.spec.keypoints["head"], robot.spec.keypoints["left_foot"]]
    q = robot.to_q(np.zeros(3), np.array([1.0, 0, 0, 0]), robot.t_pose_joint_pos())
    pos, _ = robot.frame_placements(q, frames)
    ls, lw, rs, rw, head, foot = pos[0]
    assert abs(lw[2] - ls[2]) < 0.02 and abs(rw[2] - rs[2]) < 0.02  # level [m]
    assert lw[1] - ls[1] > 0.3 and rs[1] - rw[1] > 0.3  # out to each side
    soles = foot[2] - robot.spec.sole_offset
    assert 1.1 < head[2] - soles < 1.35  # the G1 is about 1.3 m tall; its head link's origin is at the waist


def test_robot_check_reports_what_the_g1_can_do(g1_spec, capsys):
    assert main(["robot", "check", str(g1_spec)]) == 0
    out = capsys.readouterr().out
    assert "not possible on this robot" in out and "no ring, pinky" in out and "spec OK" in out


def test_an_undecidable_field_is_one_line_and_left_empty_then_check_names_it(tmp_path, capsys):
    urdf = tmp_path / "urdf" / "robot.urdf"
    urdf.parent.mkdir()
    source = fourier_urdf("gr1t1_fourier_hand_6dof")
    root = ET.parse(source).getroot()
    for link in root.iter("link"):  # feet without any shape: the sole cannot be measured
        if link.attrib["name"] in (
            "left_foot_roll_link",
            "right_foot_roll_link",
            "left_foot_pitch_link",
            "right_foot_pitch_link",
        ):
            for shape in [*link.findall("visual"), *link.findall("collision")]:
                link.remove(shape)
    for mesh in root.iter("mesh"):
        mesh.set("filename", str(source.parent / mesh.attrib["filename"]))
    text = ET.tostring(root, encoding="unicode")
    urdf.write_text(text)
    spec = tmp_path / "spec.toml"
    assert main(["robot", "init", str(urdf), "--out", str(spec)]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("harmon: undecided: sole:")
    assert "# undecided:" in spec.read_text() and "[sole]" in spec.read_text()
    assert main(["robot", "check", str(spec)]) == 2
    line = capsys.readouterr().err.strip()
    assert "sole" in line and "missing" in line and "\n" not in line


@pytest.mark.parametrize(
    "name, stem",
    [
        ("qinglong", "qinglong_fourier_hand_6dof"),
        ("gr2t2", "gr2t2_fourier_hand_12dof"),
        ("gr3", "gr3_fourier_hand_12dof"),
    ],
)
def test_the_built_in_spec_is_inits_output_with_the_documented_edits(tmp_path, name, stem):
    out = tmp_path / "spec.toml"
    assert main(["robot", "init", str(fourier_urdf(stem)), "--out", str(out), "--name", name]) == 0
    made = tomllib.loads(out.read_text())
    built = tomllib.loads((SPEC_DIR / f"{name}.toml").read_text())
    # the edits a user makes to finish a spec (README, "Your own robot")
    assert built.pop("description") == stem and made.pop("urdf").endswith(f"{stem}.urdf")
    assert made.pop("title") == "" and built.pop("title").startswith("Fourier ")
    for side in ("left", "right"):
        assert made["hands"][side].pop("title") == "" and built["hands"][side].pop("title").startswith("Fourier ")
    assert "head_height" in built["expect"] and "head_height" not in made["expect"]
    built["expect"].pop("head_height")
    assert made == built
