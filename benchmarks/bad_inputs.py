"""What each bad input gives: the command lines a new user might try, run as real processes.

    python benchmarks/bad_inputs.py [--only SUBSTRING] [--timeout 120]

Each case runs ``python -m harmon ...`` in a fresh scratch folder (with a BVH clip, a generated
run folder, a plain file and a folder of someone else's files in it) and prints one table row: the
command, the exit code, the seconds, the last line on stderr, and whether anything appeared in the
scratch folder besides what was there (for a failure: nothing may). Needs ``../shared/data`` for
the BVH cases (set ``HARMON_SHARED``).
"""

from __future__ import annotations

import argparse
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("HARMON_SHARED", REPO.parent / "shared"))
BVH = SHARED / "data" / "bandai" / "dataset-1_walk_normal_001.bvh"
LONG_TEXT = " ".join(["a person waves and then"] * 800)

# (label, arguments); "RUN" is a harmon generate output folder, "BVH" a real clip
CASES: list[tuple[str, list[str]]] = [
    ("text repeated 800 times", ["generate", LONG_TEXT, "--out", "o"]),
    ("walk -5 m, turn 99999 deg", ["generate", "walk forward -5 meters then turn 99999 degrees", "--out", "o"]),
    ("not understood at all", ["generate", "florb the grimble", "--no-render", "--out", "o"]),
    ("partly understood", ["generate", "a person waves and florbs", "--no-render", "--out", "o"]),
    ("empty description", ["generate", "", "--no-render", "--out", "o"]),
    ("text starting with -", ["generate", "-5 steps forward", "--out", "o"]),
    ("--duration 61", ["generate", "a person waves", "--duration", "61", "--out", "o"]),
    ("--duration nan", ["generate", "a person waves", "--duration", "nan", "--out", "o"]),
    ("--seed x", ["generate", "a person waves", "--seed", "x", "--out", "o"]),
    ("--mode dreaming", ["generate", "a person waves", "--mode", "dreaming", "--out", "o"]),
    ("--llm ofline (typo)", ["generate", "a person waves", "--llm", "ofline", "--out", "o"]),
    ("--llm gpt-4o without a key", ["generate", "a person waves", "--llm", "gpt-4o", "--out", "o"]),
    ("--llm replay:nowhere", ["generate", "a person waves", "--llm", "replay:nowhere", "--out", "o"]),
    (
        "replay made for another text",
        ["generate", "a person jumps", "--no-render", "--llm", "replay:RUN/agents", "--out", "o"],
    ),
    ("--llm-base-url with offline", ["generate", "a person waves", "--llm-base-url", "http://x", "--out", "o"]),
    ("--primitives loose", ["generate", "a person waves", "--primitives", "loose", "--out", "o"]),
    ("--generator library, no --library", ["generate", "a person waves", "--generator", "library", "--out", "o"]),
    ("--library without the generator", ["generate", "a person waves", "--library", ".", "--out", "o"]),
    ("--sim without --execute", ["generate", "a person waves", "--sim", "--out", "o"]),
    ("--robot gr9", ["generate", "a person waves", "--robot", "gr9", "--out", "o"]),
    ("--out an existing plain file", ["generate", "a person waves", "--no-render", "--out", "notes.txt"]),
    ("--out .", ["generate", "a person waves", "--no-render", "--out", "."]),
    ("--out ..", ["generate", "a person waves", "--no-render", "--out", ".."]),
    ("--out someone's folder", ["generate", "a person waves", "--no-render", "--out", "thesis"]),
    ("--out /proc/foo", ["generate", "a person waves", "--no-render", "--out", "/proc/foo"]),
    ("--out the input's folder", ["retarget", "data/clip.bvh", "--out", "data", "--force"]),
    ("retarget --format mdm on a BVH", ["retarget", "BVH", "--format", "mdm", "--out", "o"]),
    ("retarget --format amass on a BVH", ["retarget", "BVH", "--format", "amass", "--out", "o"]),
    ("retarget --format humanml3d on a BVH", ["retarget", "BVH", "--format", "humanml3d", "--out", "o"]),
    ("retarget --format fbx", ["retarget", "BVH", "--format", "fbx", "--out", "o"]),
    ("retarget --sample 3 on a BVH", ["retarget", "BVH", "--sample", "3", "--out", "o"]),
    ("retarget --smpl-model on a BVH", ["retarget", "BVH", "--smpl-model", "notes.txt", "--out", "o"]),
    ("retarget --fps 0", ["retarget", "BVH", "--fps", "0", "--out", "o"]),
    ("retarget a missing file", ["retarget", "nothing.bvh", "--out", "o"]),
    ("retarget a text file as .bvh", ["retarget", "fake.bvh", "--out", "o"]),
    ("retarget a truncated BVH", ["retarget", "cut.bvh", "--out", "o"]),
    ("render a BVH", ["render", "BVH", "--out", "o"]),
    ("render a text file", ["render", "fake.bvh", "--out", "o"]),
    ("render --frames 500", ["render", "RUN", "--frames", "500", "--out", "o"]),
    ("render --frames 0", ["render", "RUN", "--frames", "0", "--out", "o"]),
    ("render --size 100000", ["render", "RUN", "--size", "100000", "--out", "o"]),
    ("render --view top", ["render", "RUN", "--view", "top", "--out", "o"]),
    ("render --fps with --no-video", ["render", "RUN", "--no-video", "--fps", "10", "--out", "o"]),
    ("execute --robot-backend grx, no robot", ["execute", "RUN", "--robot-backend", "grx", "--out", "o"]),
    ("execute --robot-backend ros", ["execute", "RUN", "--robot-backend", "ros", "--out", "o"]),
    ("execute --rate 0", ["execute", "RUN", "--rate", "0", "--out", "o"]),
    ("execute --no-video without --sim", ["execute", "RUN", "--no-video", "--out", "o"]),
    ("execute a folder without motion", ["execute", "thesis", "--out", "o"]),
    ("eval a missing prompts file", ["eval", "nothing.jsonl", "--out", "o"]),
    ("eval a text file", ["eval", "notes.txt", "--out", "o"]),
    ("eval --jobs 0", ["eval", "notes.txt", "--jobs", "0", "--out", "o"]),
    ("unknown command", ["dance", "--out", "o"]),
    ("no --out", ["generate", "a person waves"]),
]
CTRL_C: list[tuple[str, list[str], float]] = [
    ("Ctrl-C after 1 s (importing)", ["generate", "a person waves", "--out", "o"], 1.0),
    ("Ctrl-C after 4 s (rendering)", ["generate", "a person waves", "--out", "o"], 4.0),
]


def _scratch(root: Path, run: Path) -> None:
    (root / "notes.txt").write_text("mine")
    (root / "thesis").mkdir()
    (root / "thesis" / "main.tex").write_text("mine")
    (root / "fake.bvh").write_text("not a motion")
    (root / "data").mkdir()
    if BVH.is_file():
        shutil.copy(BVH, root / "data" / "clip.bvh")
        (root / "cut.bvh").write_text(BVH.read_text()[:3000])


def _listing(root: Path) -> set[str]:
    return {str(p.relative_to(root)) for p in root.rglob("*")}


def _run(args: list[str], root: Path, run: Path, timeout: float, interrupt: float | None = None) -> tuple:
    args = [str(BVH) if a == "BVH" else a.replace("RUN", str(run)) for a in args]
    env = {**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
    env.pop("HARMON_LLM_API_KEY", None)
    env.pop("OPENAI_API_KEY", None)
    before = _listing(root)
    start = time.perf_counter()
    proc = subprocess.Popen(
        [sys.executable, "-m", "harmon", *args], cwd=root, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE
    )
    if interrupt is not None:
        time.sleep(interrupt)
        proc.send_signal(signal.SIGINT)
    try:
        _, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        _, err = proc.communicate()
    seconds = time.perf_counter() - start
    lines = [line for line in err.decode(errors="replace").splitlines() if line.strip()]
    new = sorted(_listing(root) - before)
    return proc.returncode, seconds, lines, new


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--only", default="", help="run only the cases whose label contains this")
    parser.add_argument("--timeout", type=float, default=120.0, help="seconds before a case is killed")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        run = Path(tmp) / "run"
        subprocess.run(
            [
                sys.executable,
                "-m",
                "harmon",
                "generate",
                "a person waves with the right hand",
                "--no-render",
                "--out",
                str(run),
            ],
            check=True,
            capture_output=True,
        )
        print(f"load average {os.getloadavg()[0]:.1f}")
        print("| input | exit | s | stderr (last line; lines) | new files |")
        print("|---|---|---|---|---|")
        cases = [(label, argv, None) for label, argv in CASES] + CTRL_C
        for k, (label, argv, interrupt) in enumerate(cases):
            if args.only not in label:
                continue
            root = Path(tmp) / f"case{k}"
            root.mkdir()
            _scratch(root, run)
            code, seconds, lines, new = _run(argv, root, run, args.timeout, interrupt)
            last = (lines[-1] if lines else "").replace("|", "\\|")[:160]
            created = ", ".join(new[:3]) + (" ..." if len(new) > 3 else "") if new else "none"
            print(f"| {label} | {code} | {seconds:.1f} | {last} ({len(lines)}) | {created} |")


if __name__ == "__main__":
    main()
