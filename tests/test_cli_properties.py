"""The command line driven with generated arguments and files: it ends cleanly, always.

Every generated command line either succeeds (exit 0) with a readable output, or fails with exit
code 2, exactly one line ``harmon: error: ...`` and no output at all (an existing ``--out`` left as
it was, no temporary folder beside it); never a traceback, never more than a minute.
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from harmon.cli import main
from harmon.io.motion_file import load_robot_motion, save_robot_motion
from tests.human_body import swaying_motion_yup, write_results
from tests.robot_motions import wave

WORDS = ["a person", "waves", "walks forward", "3 meters", "turns left", "and then", "jumps", "nods", "the right hand"]
WORDS += ["twice", "-5", "99999 degrees", "florbs", "while", "squats", "", "é", "[bold]", "'", "\n"]
PRED = {"type": "holds", "lhs": "pos.right_hand.z", "op": ">", "rhs": "pos.head.z", "for": 0.2}
NUMBERS = ["0", "1", "-1", "2.5", "60", "61", "1e9", "nan", "inf", "-inf", "x", "", "0.0001", "3", "1000"]


@pytest.fixture(scope="module")
def files(tmp_path_factory) -> dict[str, Path]:
    """Inputs of every kind, good and bad, made once."""
    root = tmp_path_factory.mktemp("inputs")
    made = {
        "joints.npy": lambda p: np.save(p, swaying_motion_yup(frames=30).astype(np.float32)),
        "results.npy": lambda p: write_results(p),
        "nan.npy": lambda p: np.save(p, np.full((10, 22, 3), np.nan)),
        "shape.npy": lambda p: np.save(p, np.zeros((7, 5))),
        "garbage.bvh": lambda p: p.write_bytes(bytes(range(256)) * 3),
        "cut.bvh": lambda p: p.write_text("HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6"),
        "empty.npz": lambda p: p.write_bytes(b""),
        "text.npz": lambda p: p.write_text("not a zip"),
        "notes.txt": lambda p: p.write_text("hello"),
        "prompts.jsonl": lambda p: p.write_text(
            json.dumps({"id": "p1", "text": "a person waves", "preds": [PRED]}) + "\n"
        ),
        "bad.jsonl": lambda p: p.write_text('{"id": "p1", "text": 3}\n[1, 2'),
    }
    paths = {}
    for name, make in made.items():
        paths[name] = root / name
        make(paths[name])
    run = root / "run"
    run.mkdir()
    save_robot_motion(wave(seconds=1.0), run / "motion.npz")
    paths["run"], paths["missing"] = run, root / "no-such-file.bvh"
    broken = root / "broken"
    broken.mkdir()
    (broken / "motion.npz").write_bytes(b"PK\x03\x04 truncated")
    paths["broken"] = broken
    return paths


def _options(draw, names: dict[str, list[str]]) -> list[str]:
    args: list[str] = []
    for flag in draw(st.lists(st.sampled_from(sorted(names)), max_size=3, unique=True)):
        values = names[flag]
        args += [flag] if not values else [flag, draw(st.sampled_from(values))]
    return args


@st.composite
def command_lines(draw, files: dict[str, Path]) -> list[str]:
    command = draw(st.sampled_from(["generate", "retarget", "render", "execute", "eval", "export"]))
    if command == "eval":
        prompts = str(files[draw(st.sampled_from(["prompts.jsonl", "bad.jsonl", "notes.txt", "missing"]))])
        options = {"--jobs": ["1", "0", "2", "100000"], "--mode": ["none", "harmon"], "--duration": ["1", "0"]}
        return [command, prompts, "--mode", "none", "--duration", "1", *_options(draw, options)]
    if command == "generate":
        text = " ".join(draw(st.lists(st.sampled_from(WORDS), min_size=1, max_size=6)))
        options = {
            "--duration": NUMBERS,
            "--seed": ["0", "3", "-1", "99999999999999999999", "x"],
            "--mode": ["harmon", "none", "retarget-only", "vlm-only", "no-head-finger", "dreaming"],
            "--primitives": ["fixed", "flexible", "loose"],
            "--llm": ["offline", "ofline", "replay:nowhere", f"replay:{files['run']}", "openai:", "replay"],
            "--generator": ["composer", "file", "library", "mdm"],
            "--motion-file": [str(files["joints.npy"]), str(files["garbage.bvh"])],
            "--execute": [],
            "--robot": ["gr1t1", "gr1t2", "gr9"],
        }
        return [command, text, "--no-render", *_options(draw, options)]
    if command == "retarget":
        source = draw(st.sampled_from(["joints.npy", "results.npy", "nan.npy", "shape.npy", "garbage.bvh", "cut.bvh"]))
        options = {
            "--format": ["auto", "bvh", "humanml3d", "hml263", "mdm", "amass", "fbx"],
            "--sample": ["0", "1", "7", "-1"],
            "--fps": NUMBERS,
            "--smpl-model": [str(files["notes.txt"])],
            "--bvh-map": [str(files["notes.txt"])],
        }
        sources = {**files, "missing": files["missing"]}
        return [command, str(sources[source]), *_options(draw, options)]
    source = str(files[draw(st.sampled_from(["run", "broken", "missing", "text.npz", "empty.npz", "cut.bvh"]))])
    if command == "render":
        options = {
            "--frames": ["1", "2", "4", "31", "500", "0", "-3"],
            "--size": ["64", "96", "8", "100000"],
            "--fps": ["10", "0", "nan", "500"],
            "--view": ["front", "side", "top"],
            "--no-video": [],
        }
        return [command, source, "--size", "64", "--no-video", *_options(draw, options)]
    if command == "export":
        options = {
            "--fps": ["30", "50", "0", "nan", "1e6", "x"],
            "--source": ["motion", "sim", "physics"],
            "--jobs": ["2"],
            "--robot": ["gr1t1", "gr9"],
        }
        formats = ["mjlab", "holosoma", "beyondmimic", "unitree-csv", "gmr", "csv", "sonic", "florbs"]
        return [command, source, "--format", draw(st.sampled_from(formats)), *_options(draw, options)]
    options = {
        "--rate": ["50", "0", "1e6", "nan", "-5"],
        "--sim": [],
        "--no-video": [],
        "--robot-backend": ["dry-run", "ros"],
        "--grx-namespace": ["gr"],
    }
    return [command, source, *_options(draw, options)]


OUTS = ["new", "nested/deeper/new", "file", "mine", "earlier", "."]


def _prepare_out(kind: str, scratch: Path) -> Path:
    out = scratch / kind
    if kind == "file":
        out.write_text("keep me")
    elif kind == "mine":
        out.mkdir()
        (out / "thesis.tex").write_text("keep me")
    elif kind == "earlier":
        out.mkdir()
        (out / "report.json").write_text("{}")
    return out


def _listing(folder: Path) -> list[str]:
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


def _valid_output(command: str, out: Path) -> bool:
    if command in ("generate", "retarget"):
        return load_robot_motion(out).num_frames >= 1 and (out / "report.json").is_file()
    if command == "render":
        return (out / "frames.png").is_file() and (out / "render.json").is_file()
    if command == "eval":
        return (out / "results.json").is_file()
    if command == "export":
        return (out / "manifest.json").is_file() and (out / "config.json").is_file()
    return (out / "execute" / "report.json").is_file()


@pytest.mark.slow
# HARMON_CLI_EXAMPLES=300 draws that many random command lines instead of the fixed 30
@settings(
    max_examples=int(os.environ.get("HARMON_CLI_EXAMPLES", "30")),
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
    derandomize=not os.environ.get("HARMON_CLI_EXAMPLES"),
    database=None,
)
@given(data=st.data())
def test_any_command_line_ends_with_0_and_an_output_or_2_and_one_line(data, files, tmp_path, capsys, monkeypatch):
    for name in ("HARMON_LLM_API_KEY", "OPENAI_API_KEY"):
        monkeypatch.delenv(name, raising=False)
    scratch = tmp_path / f"case{len(list(tmp_path.iterdir()))}"
    scratch.mkdir()
    monkeypatch.chdir(scratch)
    args = data.draw(command_lines(files), label="args")
    out = _prepare_out(data.draw(st.sampled_from(OUTS), label="out"), scratch)
    before = _listing(scratch)
    started = time.monotonic()
    code = main([*args, "--out", str(out)])
    seconds = time.monotonic() - started
    err = capsys.readouterr().err
    assert seconds < 60, f"{args} took {seconds:.0f} s"
    assert "Traceback" not in err and "internal error" not in err, err
    if code == 0:
        assert _valid_output(args[0], out), (args, err)
        return
    lines = [line for line in err.splitlines() if line.strip()]
    assert code == 2 and len(lines) == 1 and lines[0].startswith("harmon: error: "), (args, code, err)
    assert _listing(scratch) == before, args  # nothing written, nothing left half-done
