"""Robot spec v2: a valid spec loads; a bad one is one line naming the file, the field and the problem."""

from __future__ import annotations

import tomllib
from pathlib import Path

import numpy as np
import pytest

from harmon.cli import main
from harmon.errors import UnknownNameError
from harmon.robots import SpecError, get_spec, load_robot, read_spec
from harmon.robots.registry import SPEC_DIR
from harmon.robots.urdf import fourier_urdf

GR1 = SPEC_DIR / "gr1t1.toml"


def _user_spec(tmp_path: Path, edit=lambda text: text, name: str = "my_gr1") -> Path:
    """The GR1T1 spec as a user's own robot: its URDF by path, another name, ``edit`` applied."""
    text = GR1.read_text().replace('name = "gr1t1"', f'name = "{name}"')
    text = text.replace(
        'description = "gr1t1_fourier_hand_6dof"', f'urdf = "{fourier_urdf("gr1t1_fourier_hand_6dof")}"'
    )
    path = tmp_path / "spec.toml"
    path.write_text(edit(text))
    return path


def _error(path: Path) -> SpecError:
    with pytest.raises(SpecError) as info:
        load_robot(str(path))
    message = str(info.value)
    assert "\n" not in message and str(path) in message
    return info.value


def test_a_users_spec_loads_by_path_and_its_name_alone_finds_nothing(tmp_path):
    path = _user_spec(tmp_path)
    robot = load_robot(str(path))
    assert robot.spec.name == "my_gr1" and robot.spec.spec_file == path.resolve()
    assert len(robot.joint_names) == 54
    assert robot.reference == str(path.resolve()) and robot.record.spec == str(path.resolve())
    with pytest.raises(UnknownNameError, match="my_gr1"):
        load_robot("my_gr1")  # nothing is remembered: a saved motion records the spec file instead


@pytest.mark.parametrize(
    "edit, field, problem",
    [
        (lambda t: t.replace("version = 2", "version = 1"), "version", "spec version 2"),
        (lambda t: t.replace('root_frame = "base_link"', ""), "root_frame", "missing"),
        (lambda t: t.replace("[sole]", "[sole]\nheight = 3"), "sole.height", "unknown field"),
        (lambda t: t.replace("half_width = 0.04", "half_width = -0.04"), "sole.half_width", "greater than 0"),
        (
            lambda t: t.replace("close = -1, curl = [0.0, 1.592]", "close = -1, curl = [1.592, 0.0]", 1),
            "hands.left.fingers.index[0].curl",
            "open < closed",
        ),
        (lambda t: t.replace('right_foot = "right_foot_roll_link"\n\n', "\n", 1), "keypoints", "right_foot"),
        (
            lambda t: t.replace(
                '"left_hip_roll_joint", "left_hip_yaw_joint"',
                '"left_hip_roll_joint", "left_hip_yaw_joint", "waist_yaw_joint"',
                1,
            ),
            "",
            "waist_yaw_joint",
        ),
        (lambda t: t.replace('name = "my_gr1"', 'name = "My Robot"'), "name", "pattern"),
    ],
)
def test_a_bad_spec_names_its_file_field_and_problem(tmp_path, edit, field, problem):
    error = _error(_user_spec(tmp_path, edit))
    assert error.field == field and problem in str(error)


@pytest.mark.parametrize(
    "edit, field, problem",
    [
        (
            lambda t: t.replace('"head_yaw_joint", "head_roll_joint"', '"head_yaw_joint", "head_rol_joint"', 1),
            "groups.head",
            "did you mean 'head_roll_joint'",
        ),
        (
            lambda t: t.replace('torso = "torso_link"', 'torso = "chest_link"'),
            "keypoints.torso",
            "no frame 'chest_link'",
        ),
        (
            lambda t: t.replace('root_frame = "base_link"', 'root_frame = "torso_link"'),
            "root_frame",
            "root link is 'base_link'",
        ),
    ],
)
def test_names_the_urdf_lacks_are_spec_errors_too(tmp_path, edit, field, problem):
    error = _error(_user_spec(tmp_path, edit))
    assert error.field == field and problem in str(error)


def test_not_toml_and_a_missing_urdf_are_one_line_each(tmp_path):
    broken = tmp_path / "broken.toml"
    broken.write_text("name = [unclosed\n")
    with pytest.raises(SpecError, match="not valid TOML"):
        read_spec(broken)
    missing = _user_spec(tmp_path, lambda t: t.replace("gr1t1_fourier_hand_6dof.urdf", "nothing_here.urdf"))
    assert _error(missing).field == "urdf"


def test_cli_turns_a_bad_spec_into_one_line_and_exit_2(tmp_path, capsys):
    path = _user_spec(tmp_path, lambda t: t.replace("half_length = 0.12", 'half_length = "long"'))
    motion = tmp_path / "m.npy"
    np.save(motion, np.zeros((4, 22, 3)))
    code = main(["retarget", str(motion), "--robot", str(path), "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1
    assert str(path) in err and "sole.half_length" in err and "Traceback" not in err
    assert not (tmp_path / "out").exists()


def test_a_spec_cannot_take_a_built_in_name_and_unknown_names_say_how_to_give_a_path(tmp_path):
    from harmon.errors import UnknownNameError

    assert "built-in robot's name" in str(_error(_user_spec(tmp_path, name="gr1t1")))
    with pytest.raises(UnknownNameError) as info:
        get_spec("gr7")
    assert "gr1t1" in str(info.value) and "spec.toml" in str(info.value)


def test_every_built_in_spec_is_version_2_and_names_its_fourier_urdf():
    for path in SPEC_DIR.glob("*.toml"):
        raw = tomllib.loads(path.read_text())
        assert raw["version"] == 2 and raw["name"] == path.stem
        assert fourier_urdf(raw["description"]).is_file()
