"""The inputs that once ran for minutes, through ``harmon generate`` as a user runs it, timed.

    python benchmarks/long_inputs.py [--no-render] [--out DIR]

Runs the command on each input (rendering on unless ``--no-render``), prints the wall and CPU
seconds, the motion length and the notes of what was capped (``plan.json``). The target: each
finishes within 30 s on the project's 2-core machine.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

INPUTS = {
    "waves x800": "a person waves and then " * 800,
    "far walk and turn": "walk forward -5 meters then turn 99999 degrees",
}


def _run(text: str, out: Path, render: bool) -> tuple[float, float, int]:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    cmd = [sys.executable, "-m", "harmon", "generate", text, "--out", str(out)] + ([] if render else ["--no-render"])
    done = subprocess.run(cmd, capture_output=True, text=True, check=False)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        print(done.stderr.strip().splitlines()[-1] if done.stderr.strip() else f"exit {done.returncode}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, done.returncode


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-render", action="store_true")
    parser.add_argument("--out", type=Path, default=None, help="keep the outputs here")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        root = args.out or Path(tmp)
        worst = 0.0
        for name, text in INPUTS.items():
            out = root / name.replace(" ", "_")
            wall, cpu, code = _run(text, out, not args.no_render)
            worst = max(worst, wall)
            plan = json.loads((out / "plan.json").read_text())["plan"] if code == 0 else {}
            print(f"{name}: exit {code}, {wall:.1f} s wall, {cpu:.1f} s CPU, motion {plan.get('duration', 0):.1f} s")
            for note in plan.get("notes", []):
                print(f"  note: {note}")
    print(f"slowest: {worst:.1f} s (target 30 s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
