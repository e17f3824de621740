"""Shared fixtures: paths to ../shared data (skipped when absent), the robot model."""

from __future__ import annotations

import functools
import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("HARMON_SHARED", REPO.parent / "shared"))

os.environ.setdefault("MUJOCO_GL", "egl")


@pytest.fixture(scope="session")
def shared_data() -> Path:
    path = SHARED / "data"
    if not path.is_dir():
        pytest.skip(f"shared test data not found at {path} (set HARMON_SHARED to the shared folder)")
    return path


@pytest.fixture(scope="session")
def shared_eval() -> Path:
    path = SHARED / "eval"
    if not path.is_dir():
        pytest.skip(f"shared evaluation prompts not found at {path}")
    return path


@pytest.fixture(scope="session")
def robot():
    from harmon.robots import load_robot

    return load_robot("gr1t1")


class _SkippedModule(pytest.Module):
    def collect(self):
        pytest.skip("the learned generators need torch: pip install -e '.[test]'", allow_module_level=True)


@functools.cache
def _torch_importable() -> bool:
    try:
        import torch  # noqa: F401
    except ImportError:
        return False
    return True


def pytest_pycollect_makemodule(module_path, parent):
    """Test files of the learned priors import torch; without it they are skipped with the reason."""
    if module_path.name.startswith("test_learned_") and not _torch_importable():
        return _SkippedModule.from_parent(parent, path=module_path)
    return None


@pytest.fixture(scope="session")
def g1_spec(tmp_path_factory) -> Path:
    """The Unitree G1 spec exactly as ``harmon robot init`` writes it (named ``g1``)."""
    from harmon.cli import main

    urdf = SHARED / "robots" / "unitree_g1" / "g1_29dof_with_hand_rev_1_0.urdf"
    if not urdf.is_file():
        pytest.skip(f"the Unitree G1 URDF is not at {urdf}")
    out = tmp_path_factory.mktemp("g1") / "spec.toml"
    assert main(["robot", "init", str(urdf), "--out", str(out), "--name", "g1"]) == 0
    return out


@pytest.fixture(scope="session")
def g1_body_spec(tmp_path_factory) -> Path:
    """The Unitree G1 with rubber hands (29 body joints, no finger joints), named ``g1body``."""
    from harmon.cli import main

    urdf = SHARED / "robots" / "unitree_g1" / "g1_29dof_rev_1_0.urdf"
    if not urdf.is_file():
        pytest.skip(f"the Unitree G1 URDF is not at {urdf}")
    out = tmp_path_factory.mktemp("g1body") / "spec.toml"
    assert main(["robot", "init", str(urdf), "--out", str(out), "--name", "g1body"]) == 0
    return out
