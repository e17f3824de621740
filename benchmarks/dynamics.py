"""Dynamic consistency before and after the dynamics filter, motion by motion.

    python benchmarks/dynamics.py [--data ../shared/data] [--robot gr1t1] [--set acceptance|bandai|all]

Each motion is made twice through the pipeline, as the commands make it: generated descriptions with
``harmon.pipeline.generate`` (composer, offline editing, no rendering), motion files with
``retarget_file``; once with ``--dynamics off`` (before) and once with the filter (after). Each
final ``motion.npz`` is measured by ``harmon.quality.dynamics``: the external force [% of body
weight] mean and 95th percentile, the share of contact frames with the ZMP outside the support
polygon, the flight frames and their largest departure from a ballistic arc [cm], and the share of
single-support frames with the CoM over the stance sole. The acceptance set: walks and turns (5 %
mean, 10 % ZMP outside), bows, waves and squats (1 %), standing on one leg (CoM over the sole on 95
%), and the Bandai walk clips.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
WALKS = ("a person walks forward", "a person walks in a circle", "a person turns left", "a person walks backward")
STILL = ("a person bows", "a person waves with the right hand", "a person squats")
ONE_LEG = ("a person stands on one leg",)
OTHER = ("a person jumps", "a person kicks with the right foot")
BANDAI_WALKS = ("walk", "walk-back", "walk-left", "walk-right", "walk-turn-left", "walk-turn-right")


def cases(data: Path, which: str) -> list[tuple[str, str, str]]:
    """(kind, name, text or path): kind "walk", "still", "one_leg" or "other"."""
    out = [("walk", t, t) for t in WALKS] + [("still", t, t) for t in STILL] + [("one_leg", t, t) for t in ONE_LEG]
    bandai = sorted((data / "bandai").glob("*.bvh"))
    walks = [p for p in bandai if p.stem.split("_")[1] in BANDAI_WALKS]
    if which == "bandai":
        out = []
    if which in ("acceptance", "bandai"):
        out += [("walk", p.stem, str(p)) for p in walks]
    if which == "all":
        out += [("other", t, t) for t in OTHER]
        out += [("walk" if p in walks else "other", p.stem, str(p)) for p in bandai]
    return out


def make(source: str, dynamics: str, robot, out: Path) -> tuple[object, float]:
    """The final motion of the pipeline for ``source`` (a description or a motion file), and seconds."""
    from harmon.dynamics import DynamicsConfig
    from harmon.pipeline import generate, retarget_file

    config = DynamicsConfig(dynamics=dynamics)  # type: ignore[arg-type]
    start = time.perf_counter()
    if Path(source).is_file():
        result = retarget_file(Path(source), out, robot=robot, dynamics=config, force=True)
    else:
        result = generate(source, out, robot=robot, render=False, dynamics=config, force=True)
    return result.motion, time.perf_counter() - start


def measure(motion, robot) -> dict:
    from harmon.quality.dynamics import dynamics_quality
    from harmon.quality.sample import MotionSample

    return dynamics_quality(MotionSample.of(motion, robot)).as_dict()


def row(kind: str, name: str, before: dict, after: dict) -> str:
    def cell(q: dict) -> str:
        one_leg = f"{100 * q['com_over_stance_share']:5.1f}" if q["single_support_frames"] else "    -"
        return (
            f"{q['external_force_mean_pct']:6.2f} {q['external_force_p95_pct']:6.1f} {100 * q['zmp_outside_share']:5.1f}"
            f" {q['flight_frames']:3d} {q['flight_ballistic_error_cm']:5.1f} {one_leg}"
        )

    return f"{kind:7s} {name[:36]:36s} | {cell(before)} | {cell(after)}"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    parser.add_argument("--robot", default="gr1t1")
    parser.add_argument("--set", choices=["acceptance", "bandai", "all"], default="acceptance")
    args = parser.parse_args()

    from harmon.robots import load_robot

    robot = load_robot(args.robot)
    head = "mean%   p95% zmp%  fl  ball  1leg"
    print(f"{'kind':7s} {'motion':36s} | {'before: ' + head:41s} | after: {head}")
    summary: dict[str, list[tuple[dict, dict]]] = {}
    seconds = {"off": 0.0, "on": 0.0}
    with tempfile.TemporaryDirectory() as tmp:
        for k, (kind, name, source) in enumerate(cases(args.data, args.set)):
            motions = {}
            for dynamics in ("off", "on"):
                motions[dynamics], took = make(source, dynamics, robot, Path(tmp) / f"{k}_{dynamics}")
                seconds[dynamics] += took
            before, after = measure(motions["off"], robot), measure(motions["on"], robot)
            summary.setdefault(kind, []).append((before, after))
            print(row(kind, name, before, after), flush=True)
    print()
    for kind, pairs in summary.items():
        for label, index in (("before", 0), ("after", 1)):
            q = [p[index] for p in pairs]
            worst = max(x["external_force_mean_pct"] for x in q)
            zmp = max(x["zmp_outside_share"] for x in q)
            legs = [x["com_over_stance_share"] for x in q if x["single_support_frames"]]
            one_leg = f", CoM over the stance sole {100 * min(legs):.1f} % at worst" if kind == "one_leg" else ""
            print(
                f"{kind:7s} {label:6s}: external force {np.mean([x['external_force_mean_pct'] for x in q]):.2f} % of body"
                f" weight on average (worst motion {worst:.2f} %), ZMP outside on {100 * zmp:.1f} % of contact frames"
                f" at worst{one_leg}"
            )
    print(f"pipeline seconds: {seconds['off']:.1f} without the filter, {seconds['on']:.1f} with it")
    return 0


if __name__ == "__main__":
    sys.exit(main())
