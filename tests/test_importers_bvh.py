"""BVH import: parsing, forward kinematics, joint-name presets and user mappings, units, bad files."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from harmon.errors import InputError, MotionFormatError
from harmon.motion.canonical import facing_yaw
from harmon.motion.importers.bvh import load_bvh
from harmon.motion.importers.bvh_map import BANDAI, PRESETS, detect_preset
from harmon.motion.importers.bvh_reader import read_bvh
from harmon.skeleton import INDEX, JOINT_NAMES, PARENTS
from tests.human_body import OFFSETS_YUP

WAVE_RIGHT = "dataset-2_wave-right-hand_normal_001.bvh"


def write_bvh(path: Path, names, parents, offsets, channels, frames: list[list[float]], dt=1 / 30) -> Path:
    """A BVH file of the given hierarchy (joints in order, parents before children) and motion."""
    lines = ["HIERARCHY"]

    def emit(j: int, depth: int) -> None:
        pad = "  " * depth
        lines.append(f"{pad}{'ROOT' if parents[j] < 0 else 'JOINT'} {names[j]}")
        lines.append(pad + "{")
        lines.append(f"{pad}  OFFSET {' '.join(f'{v:.6f}' for v in offsets[j])}")
        lines.append(f"{pad}  CHANNELS {len(channels[j])} {' '.join(channels[j])}")
        kids = [k for k, p in enumerate(parents) if p == j]
        for k in kids:
            emit(k, depth + 1)
        if not kids:
            lines.extend([f"{pad}  End Site", f"{pad}  {{", f"{pad}    OFFSET 0 0 0", f"{pad}  }}"])
        lines.append(pad + "}")

    emit(0, 0)
    lines += ["MOTION", f"Frames: {len(frames)}", f"Frame Time: {dt:.7f}"]
    lines += [" ".join(f"{v:.6f}" for v in row) for row in frames]
    path.write_text("\n".join(lines) + "\n")
    return path


ROOT6 = ("Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation")


def chain_file(tmp_path: Path, order: str, angles_deg) -> Path:
    """Root at (0, 90, 0) cm; joint A 10 cm up; joint B 20 cm along +x of A, A rotated by angles."""
    rot = tuple(f"{a.upper()}rotation" for a in order)
    return write_bvh(
        tmp_path / f"chain_{order}.bvh",
        ["Root", "A", "B"],
        [-1, 0, 1],
        [(0, 0, 0), (0, 10, 0), (20, 0, 0)],
        [ROOT6, rot, rot],
        [[0, 90, 0, 0, 0, 0, *angles_deg, 0, 0, 0]],
    )


def test_forward_kinematics_of_a_quarter_turn(tmp_path):
    positions = read_bvh(chain_file(tmp_path, "zxy", [90, 0, 0])).world_positions()[0]
    assert np.allclose(positions[1], [0, 100, 0])
    assert np.allclose(positions[2], [0, 120, 0], atol=1e-9)  # +x bone turned 90 deg about z points up


@pytest.mark.parametrize("order", ["xyz", "zyx", "yzx", "zxy"])
def test_any_rotation_channel_order(tmp_path, order):
    angles = [30.0, -50.0, 70.0]
    positions = read_bvh(chain_file(tmp_path, order, angles)).world_positions()[0]
    expected = np.array([0, 100, 0]) + Rotation.from_euler(order.upper(), angles, degrees=True).apply([20, 0, 0])
    assert np.allclose(positions[2], expected)


def test_names_with_spaces_crlf_and_byte_order_mark(tmp_path):
    path = chain_file(tmp_path, "zxy", [90, 0, 0])
    text = path.read_text().replace("JOINT A", "JOINT Left Arm").replace("\n", "\r\n")
    path.write_bytes(b"\xef\xbb\xbf" + text.encode())
    clip = read_bvh(path)
    assert clip.names == ("Root", "Left Arm", "B")
    assert np.allclose(clip.world_positions()[0, 2], [0, 120, 0], atol=1e-9)


def custom_skeleton_file(tmp_path: Path, name="custom.bvh", up="z", bad=None) -> Path:
    """The 22-joint test body in cm with names 'J_<smpl>', Z up (or Y up), standing still."""
    offsets = np.array([OFFSETS_YUP[n] for n in JOINT_NAMES]) * 100.0
    if up == "z":
        offsets = offsets[:, [0, 2, 1]] * np.array([1.0, -1.0, 1.0])  # Y up -> Z up, a rotation
    channels = [ROOT6] + [("Zrotation", "Yrotation", "Xrotation")] * 21
    frames = [[*offsets[0], *([0.0] * 66)] for _ in range(5)]
    if bad == "nan":
        frames[3][7] = float("nan")
    return write_bvh(tmp_path / name, [f"J_{n}" for n in JOINT_NAMES], list(PARENTS), offsets, channels, frames)


def custom_mapping(**extra) -> dict:
    return {**{n: f"J_{n}" for n in JOINT_NAMES}, **extra}


def test_user_mapping_with_units_and_up_detected(tmp_path):
    path = custom_skeleton_file(tmp_path)
    motion = load_bvh(path, bvh_map=custom_mapping())
    thigh = np.linalg.norm(motion.joints[0, INDEX["l_knee"]] - motion.joints[0, INDEX["l_hip"]])
    assert thigh * 100 == pytest.approx(np.linalg.norm(OFFSETS_YUP["l_knee"]) * 100, abs=0.01)  # cm -> m
    assert motion.joints[0, INDEX["head"], 2] > 1.4  # Z up detected, standing
    assert motion.joints[0, INDEX["l_hip"], 1] > 0  # left on +y
    assert motion.fps == 30.0


def test_user_mapping_file_sets_scale_and_up(tmp_path):
    path = custom_skeleton_file(tmp_path, up="y")
    mapping = tmp_path / "map.json"
    mapping.write_text(json.dumps(custom_mapping(scale=0.005, up="y")))
    motion = load_bvh(path, bvh_map=mapping)
    assert motion.joints[0, INDEX["head"], 2] == pytest.approx(
        0.5 * load_bvh(path, bvh_map=custom_mapping()).joints[0, INDEX["head"], 2]
    )


def test_mapping_errors_name_the_problem(tmp_path):
    path = custom_skeleton_file(tmp_path)
    with pytest.raises(InputError, match="no BVH joint-name preset fits.*J_pelvis"):
        load_bvh(path)
    with pytest.raises(InputError, match="lacks: J_spine9"):
        load_bvh(path, bvh_map=custom_mapping(spine1="J_spine9"))
    with pytest.raises(InputError, match="unknown SMPL joints \\['tail'\\]"):
        load_bvh(path, bvh_map=custom_mapping(tail="J_head"))
    partial = custom_mapping()
    del partial["l_wrist"]
    with pytest.raises(InputError, match="lacks SMPL joints: l_wrist"):
        load_bvh(path, bvh_map=partial)
    broken = tmp_path / "broken.json"
    broken.write_text("{not json")
    with pytest.raises(InputError, match="not valid JSON"):
        load_bvh(path, bvh_map=broken)
    with pytest.raises(InputError, match="no such BVH mapping file"):
        load_bvh(path, bvh_map=tmp_path / "nope.json")


def test_bad_files_give_one_line_errors(tmp_path, shared_data):
    text = (shared_data / "bandai" / WAVE_RIGHT).read_text()
    lines = text.splitlines()
    cases = {
        "fewer frames than the header": ("\n".join(lines[:-20]), "header says 187 frames, file has 167"),
        "a short line": ("\n".join(lines[:-1] + [lines[-1][: len(lines[-1]) // 2]]), "frame 186 has"),
        "no motion": (text[: text.index("MOTION")], "no MOTION section"),
        "cut hierarchy": (text[:400] + "\nMOTION\nFrames: 1\nFrame Time: 0.03\n0 0 0\n", "HIERARCHY"),
        "not a number": (text.replace("93.182700", "9x.18", 1), "not a number"),
        "twice": (text.replace("JOINT Spine", "JOINT Hips", 1), "'Hips' appears twice"),
        "nan": (text.replace("93.182700", "nan", 1), "frame 0 holds NaN"),
    }
    for name, (content, message) in cases.items():
        path = tmp_path / f"{name}.bvh"
        path.write_text(content)
        with pytest.raises(MotionFormatError, match=message) as info:
            load_bvh(path)
        assert str(path) in str(info.value) and "\n" not in str(info.value), name
    with pytest.raises(InputError, match="no such BVH file"):
        load_bvh(tmp_path / "missing.bvh")


@pytest.fixture(scope="module")
def bandai(shared_data):
    return {p.name.split("_")[1]: load_bvh(p) for p in sorted((shared_data / "bandai").glob("*.bvh"))}


def test_every_bandai_clip_imports_with_the_bandai_preset(shared_data, bandai):
    assert len(bandai) == 23
    clip = read_bvh(shared_data / "bandai" / WAVE_RIGHT)
    assert detect_preset(clip.names, clip.source) is PRESETS["bandai"]
    for name, motion in bandai.items():
        assert motion.fps == 30.0, name
        head = motion.joints[0, INDEX["head"], 2]
        assert 1.15 < head < 1.45, (name, head)  # head joint [m]: cm scaled, standing (dash leans)
        toes = (
            motion.joints[0, [INDEX["l_foot"], INDEX["r_foot"]]]
            - motion.joints[0, [INDEX["l_ankle"], INDEX["r_ankle"]]]
        )
        assert np.max(toes[:, 0]) > 0.03, name  # the stance foot's toes point +x: facing +x
        assert motion.joints[0, INDEX["l_hip"], 1] > 0.03 > -0.03 > motion.joints[0, INDEX["r_hip"], 1], name


def test_bandai_bone_lengths_match_the_file_in_metres(bandai):
    joints = bandai["bow"].joints
    thigh = np.linalg.norm(joints[:, INDEX["l_knee"]] - joints[:, INDEX["l_hip"]], axis=1)
    assert np.allclose(thigh, 0.390811, atol=1e-5)  # UpperLeg_L -> LowerLeg_L OFFSET 39.0811 cm
    shin = np.linalg.norm(joints[:, INDEX["r_ankle"]] - joints[:, INDEX["r_knee"]], axis=1)
    assert np.allclose(shin, 0.409854, atol=1e-4)


def test_bandai_left_and_right_are_the_actors(bandai):
    def above_shoulder(motion, side):  # [m] highest the wrist gets over its shoulder
        j = motion.joints
        return float(np.max(j[:, INDEX[f"{side}_wrist"], 2] - j[:, INDEX[f"{side}_shoulder"], 2]))

    assert above_shoulder(bandai["wave-right-hand"], "r") > 0.25
    assert above_shoulder(bandai["wave-right-hand"], "l") < -0.3
    assert above_shoulder(bandai["wave-left-hand"], "l") > 0.25
    assert above_shoulder(bandai["wave-left-hand"], "r") < -0.3
    raise_left = bandai["raise-up-left-hand"].joints
    assert np.max(raise_left[:, INDEX["l_wrist"], 2] - raise_left[:, INDEX["head"], 2]) > 0.05
    assert np.max(raise_left[:, INDEX["r_wrist"], 2] - raise_left[:, INDEX["r_shoulder"], 2]) < -0.3


def test_bandai_walks_have_sane_speed_and_turns(bandai):
    walk = bandai["walk"]
    pelvis = walk.joints[:, INDEX["pelvis"]]
    speed = np.linalg.norm(pelvis[-1, :2] - pelvis[0, :2]) / walk.duration
    assert 0.9 < speed < 1.6  # [m/s] an ordinary walk
    assert pelvis[-1, 0] > 6.0 and abs(pelvis[-1, 1]) < 1.0  # forward is +x
    assert bandai["walk-back"].joints[-1, INDEX["pelvis"], 0] < -1.0
    for name, sign in (("walk-turn-left", 1), ("walk-turn-right", -1)):
        yaw = np.degrees(np.unwrap(facing_yaw(bandai[name].joints)))
        assert sign * yaw[-1] > 60, (name, yaw[-1])  # left turns are counter-clockwise seen from above


def test_smpl22_template_preset_in_metres(shared_data):
    path = shared_data / "humanml3d" / "smpl22_template.bvh"
    clip = read_bvh(path)
    assert detect_preset(clip.names, clip.source) is PRESETS["smpl22"]
    motion = load_bvh(path)
    assert motion.fps == 60.0 and motion.num_frames == 720
    femur = np.linalg.norm(motion.joints[:, INDEX["l_knee"]] - motion.joints[:, INDEX["l_hip"]], axis=1)
    assert np.allclose(femur, np.linalg.norm([0.034277, -0.375199, -0.004496]), atol=1e-5)


def test_bandai_preset_as_a_user_mapping_gives_the_same_motion(shared_data, tmp_path, bandai):
    mapping = tmp_path / "bandai.json"
    mapping.write_text(json.dumps({"joints": BANDAI, "up": "y", "scale": 0.01}))
    motion = load_bvh(shared_data / "bandai" / WAVE_RIGHT, bvh_map=mapping, fps=60)
    assert np.allclose(motion.joints, bandai["wave-right-hand"].joints)
    assert motion.fps == 60.0
