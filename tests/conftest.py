"""Shared fixtures: paths to ../shared data (skipped when absent), the robot model."""

from __future__ import annotations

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
