"""Retargeting speed and quality on the shared motion clips, on one core.

    python benchmarks/retarget_speed.py [--data ../shared/data] [--robot gr1t1]

Prints a per-clip table (frames, IK frames/s, mean/max keypoint error in cm, T-pose residual,
limit violations) and the overall IK frames per second.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def clips(data: Path) -> list[Path]:
    paths = sorted((data / "bandai").glob("*.bvh"))
    hml = data / "humanml3d"
    paths += [hml / "012314_joints.npy", hml / "012314_vecs.npy", hml / "000612_vecs.npy"]
    return [p for p in paths if p.exists()]


def violations(robot, motion) -> tuple[int, int]:
    q = robot.reorder(motion)
    pos = int(np.sum((q < robot.lower - 1e-6) | (q > robot.upper + 1e-6)))
    vel = int(np.sum(np.abs(np.diff(q, axis=0)) * motion.fps > robot.velocity * 1.001))
    return pos, vel


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    parser.add_argument("--robot", default="gr1t1")
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})

    from harmon.motion import load_motion
    from harmon.retarget import retarget
    from harmon.robots import load_robot

    robot = load_robot(args.robot)
    retarget(load_motion(clips(args.data)[0]), robot)  # warm-up: model building, imports
    total_frames, total_ik = 0, 0.0
    print(f"{'clip':44s} {'frames':>6s} {'f/s':>7s} {'mean cm':>8s} {'max cm':>7s} {'T-pose cm':>9s} {'viol':>5s}")
    for path in clips(args.data):
        human = load_motion(path)
        start, cpu = time.perf_counter(), time.process_time()
        result = retarget(human, robot)
        wall = time.perf_counter() - start
        ik = time.process_time() - cpu  # CPU seconds of this process: robust to a busy machine
        err = result.report["keypoint_error"]
        pos, vel = violations(robot, result.motion)
        total_frames += result.motion.num_frames
        total_ik += ik
        print(
            f"{path.name[:44]:44s} {result.motion.num_frames:6d} {result.motion.num_frames / ik:7.0f}"
            f" {err['mean_cm']:8.2f} {err['max_cm']:7.1f} {result.fit.summary()['residual_mean_cm']:9.2f}"
            f" {pos + vel:5d}   ({wall:.2f} s total)"
        )
    print(
        f"\nretargeting: {total_frames} frames in {total_ik:.2f} CPU s = {total_frames / total_ik:.0f} frames/s on one core"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
