"""The text read exactly, on several robots: ``eval/text_prompts.jsonl`` and the shared dev prompts
evaluated on each robot, and the two distance checks on every built-in robot (and any spec given).

    python benchmarks/text_prompts.py [--robot NAME_OR_SPEC ...] [--out DIR]

Prints, per robot, prompts passed / total for both files (with the predicates not applicable there:
a finger or head the robot does not have), the largest head pitch [deg] of the motions whose text
moves no head (the plan has no head cue), and where "walks forward two meters" ends and how far
from the start "walks forward three meters, turns around and walks back to the start" ends.
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

import numpy as np

from harmon.evaluate.runner import EvalOptions, run_eval
from harmon.evaluate.signals import Signals
from harmon.pipeline import EditOptions, generate
from harmon.robots import available, load_robot

ROOT = Path(__file__).resolve().parents[1]
FILES = (ROOT / "eval" / "text_prompts.jsonl", ROOT.parent / "shared" / "eval" / "dev_prompts.jsonl")
AHEAD = "a person walks forward two meters"
BACK = "a person walks forward three meters, turns around and walks back to the start"


def _distances(robot: str, out: Path) -> tuple[float, float]:
    """(root x [m] at the end of AHEAD, distance [m] from the start at the end of BACK)."""
    model = load_robot(robot)
    ahead = Signals(generate(AHEAD, out / "ahead", robot=model, render=False).motion, robot=model)
    back = Signals(generate(BACK, out / "back", robot=model, render=False).motion, robot=model)
    return float(ahead["root.x"][-1]), float(np.hypot(back["root.x"][-1], back["root.y"][-1]))


def _head_pitch(folder: Path, robot: str) -> float:
    """[deg] the largest |head pitch| over the prompts of an eval folder whose plan has no head cue."""
    from harmon.io.motion_file import load_robot_motion

    model = load_robot(robot)
    worst = 0.0
    for plan_file in folder.glob("*/plan.json"):
        if json.loads(plan_file.read_text())["plan"].get("head"):
            continue
        signals = Signals(load_robot_motion(plan_file.parent), robot=model)
        if signals.missing("head.pitch") is None:
            worst = max(worst, float(abs(signals["head.pitch"]).max()))
    return worst


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", action="append", help="built-in name or spec.toml (default: every built-in)")
    parser.add_argument("--out", type=Path, help="keep the outputs here")
    args = parser.parse_args()
    robots = args.robot or list(available())
    with tempfile.TemporaryDirectory() as scratch:
        out = args.out or Path(scratch)
        for robot in robots:
            name = Path(robot).stem if robot.endswith(".toml") else robot
            cells = []
            for prompts in FILES:
                if not prompts.is_file():
                    continue
                folder = out / name / prompts.stem
                options = EvalOptions(robot=robot, edit=EditOptions())
                run = run_eval(prompts, folder, options, robot=load_robot(robot), force=True)
                s = run.summary()
                level = _head_pitch(folder, robot)
                cells.append(f"{prompts.stem} {s['passed']}/{s['total']} ({s['predicates_not_applicable']} n/a)")
                cells.append(f"head pitch without head cues <= {level:.1f} deg")
            ahead, home = _distances(robot, out / name / "distances")
            print(f"{name:12s} {'; '.join(cells)}; two meters -> {ahead:.3f} m; back to the start -> {home:.3f} m off")


if __name__ == "__main__":
    main()
