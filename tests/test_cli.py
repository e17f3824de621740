"""How every run of ``harmon`` ends: one line and exit 2, Ctrl-C, --debug, --version, --help."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from harmon import __version__
from harmon.cli import COMMANDS, main

REPO = Path(__file__).resolve().parents[1]


def _run(args, capsys):
    code = main(args)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_version_and_help_show_choices_and_defaults(capsys, monkeypatch):
    monkeypatch.setenv("COLUMNS", "200")
    assert _run(["--version"], capsys)[:2] == (0, f"harmon {__version__}\n")
    code, out, _ = _run(["generate", "--help"], capsys)
    assert code == 0
    flat = " ".join(out.split())
    for shown in (
        "<harmon|retarget-only|vlm-only|no-head-finger|none>",
        "<fixed|flexible>",
        "<dry-run|grx>",
        "[default: 0]",
    ):
        assert shown in flat, shown
    assert "<bool>" not in out and "<str>  Registered" not in out  # flags take no value; names say what they are
    assert _run([], capsys)[0] == 0  # no command: the overview


def test_every_registered_command_loads_and_has_help(capsys):
    for name in COMMANDS:
        code, out, err = _run([name, "--help"], capsys)
        assert code == 0 and f"Usage: harmon {name}" in " ".join(out.split()) and err == "", name


def test_an_internal_error_is_one_line_and_debug_adds_the_traceback(tmp_path, capsys, monkeypatch):
    import harmon.pipeline

    def broken(*args, **kwargs):
        raise ZeroDivisionError("division by zero")

    monkeypatch.setattr(harmon.pipeline, "retarget_file", broken)
    args = ["retarget", "x.bvh", "--out", str(tmp_path / "o")]
    code, _, err = _run(args, capsys)
    assert code == 2 and err.strip().splitlines() == [
        "harmon: internal error: ZeroDivisionError: division by zero (a bug; run again with --debug for the traceback)"
    ]
    code, _, err = _run([*args, "--debug"], capsys)
    assert (
        code == 2 and "Traceback (most recent call last)" in err and err.strip().endswith("--debug for the traceback)")
    )


def test_usage_errors_are_one_line(tmp_path, capsys):
    for args, needle in (
        (["generate", "a person waves"], "Missing option '--out'"),
        (["generate", "x", "--out", str(tmp_path / "o"), "--seed", "x"], "Invalid value for '--seed'"),
        (["dance"], "No such command 'dance'"),
    ):
        code, _, err = _run(args, capsys)
        assert code == 2 and err.count("\n") == 1 and needle in err, err


def _interrupted(
    args: list[str], after: float, sig: int, cwd: Path, when_written: bool = False
) -> subprocess.CompletedProcess:
    """Run harmon, send ``sig`` after ``after`` seconds (or once its temporary folder appeared)."""
    env = {**os.environ, "MUJOCO_GL": "egl"}
    proc = subprocess.Popen(
        [sys.executable, "-m", "harmon", *args], cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE
    )
    deadline = time.monotonic() + (120.0 if when_written else after)
    while time.monotonic() < deadline and not (when_written and any(cwd.glob(".out.*.tmp/motion.npz"))):
        time.sleep(0.05)
    proc.send_signal(sig)
    out, err = proc.communicate(timeout=60)
    return subprocess.CompletedProcess(proc.args, proc.returncode, out.decode(), err.decode())


@pytest.mark.slow
@pytest.mark.parametrize(
    ("after", "sig", "code", "written"),
    [(1.0, signal.SIGINT, 130, False), (0.0, signal.SIGINT, 130, True), (0.0, signal.SIGTERM, 143, True)],
)
def test_ctrl_c_exits_130_with_one_line_and_leaves_nothing(tmp_path, after, sig, code, written):
    """While importing (1 s) and while rendering: one line, nothing half-written; the line says an
    unfinished output was removed when there was one."""
    args = ["generate", "a person waves with the right hand and walks forward", "--out", "out"]
    done = _interrupted(args, after, sig, tmp_path, when_written=written)
    assert done.returncode == code, done.stderr
    how = "Ctrl-C" if sig == signal.SIGINT else "SIGTERM"
    assert done.stderr.count("\n") == 1 and f"stopped by {how}" in done.stderr
    assert ("the unfinished output was removed" in done.stderr) or not written, done.stderr
    assert list(tmp_path.iterdir()) == []  # neither out/ nor a hidden temporary folder


@pytest.mark.slow
def test_the_folder_of_a_killed_run_is_cleaned_by_the_next_run(tmp_path):
    args = ["generate", "a person waves with the right hand", "--out", "out"]
    killed = _interrupted(args, 0.0, signal.SIGKILL, tmp_path, when_written=True)  # while rendering
    assert killed.returncode == -signal.SIGKILL
    left = [p.name for p in tmp_path.iterdir()]
    assert len(left) == 1 and left[0].startswith(".out.") and left[0].endswith(".tmp")  # what a kill -9 leaves
    again = subprocess.run(
        [sys.executable, "-m", "harmon", *args, "--no-render"], cwd=tmp_path, capture_output=True, text=True
    )
    assert again.returncode == 0, again.stderr
    assert [p.name for p in tmp_path.iterdir()] == ["out"]


@pytest.mark.slow
def test_ctrl_c_does_not_wait_for_a_model_request_in_flight(tmp_path):
    from tests.chat_server import ChatServer, Reply

    with ChatServer(lambda role, body, n: Reply("{}", delay=60.0)) as server:
        env = {**os.environ, "MUJOCO_GL": "egl", "HARMON_LLM_API_KEY": "sk-test"}
        args = ["generate", "a person waves", "--out", "out", "--no-render", "--llm", "slow-vlm"]
        proc = subprocess.Popen(
            [sys.executable, "-m", "harmon", *args, "--llm-base-url", server.base_url],
            cwd=tmp_path,
            env=env,
            stderr=subprocess.PIPE,
            text=True,
        )
        deadline = time.monotonic() + 60
        while not server.requests and time.monotonic() < deadline:
            time.sleep(0.05)
        proc.send_signal(signal.SIGINT)
        sent = time.monotonic()
        _, err = proc.communicate(timeout=30)
    assert proc.returncode == 130 and time.monotonic() - sent < 10, err
    assert err.count("\n") == 1 and list(tmp_path.iterdir()) == []
