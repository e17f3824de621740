"""Retargeting speed and quality on the shared motion clips, on one core, beside a plain pink baseline.

    pip install -e ".[bench]"   # pin-pink, for the baseline
    python benchmarks/retarget_speed.py [--data ../shared/data] [--robot gr1t1] [--clips bandai|all] [--no-baseline]

For every clip (the fastest of ``--repeat`` runs): this retargeter (``harmon.retarget.retarget``) and a plain per-frame pink IK on the
same fitted targets (9 frame tasks: pelvis, elbows, wrists, knees, ankles; configuration and
velocity limits; 3 iterations per frame, warm-started from the previous frame). Prints frames/s
(CPU time of this process, shape fitting included for both), mean keypoint error [cm], mean limb
direction error [deg] (``harmon.quality.tracking``) and sliding share for each, then the totals.
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
BASELINE_TASKS = ("pelvis", "l_elbow", "r_elbow", "l_wrist", "r_wrist", "l_knee", "r_knee", "l_ankle", "r_ankle")
BASELINE_ITERATIONS = 3
BASELINE_POSITION_COST = {
    "pelvis": 1.0,
    "l_elbow": 0.8,
    "r_elbow": 0.8,
    "l_wrist": 1.0,
    "r_wrist": 1.0,
    "l_knee": 0.5,
    "r_knee": 0.5,
    "l_ankle": 2.0,
    "r_ankle": 2.0,
}  # [cost]/[m]
BASELINE_ORIENTATION_COST = {"pelvis": 1.0, "l_ankle": 0.3, "r_ankle": 0.3}  # [cost]/[rad]


def clips(data: Path, which: str) -> list[Path]:
    paths = sorted((data / "bandai").glob("*.bvh"))
    if which == "all":
        hml = data / "humanml3d"
        paths += [hml / "012314_joints.npy", hml / "012314_vecs.npy", hml / "000612_vecs.npy"]
    return [p for p in paths if p.exists()]


def pink_baseline(human, robot):
    """A robot motion from plain per-frame pink IK on the targets this project fits (see the module doc)."""
    import pink
    import pinocchio as pin
    from pink.limits import ConfigurationLimit, VelocityLimit
    from pink.tasks import FrameTask, PostureTask

    from harmon.geometry import xyzw_to_wxyz
    from harmon.retarget.placement import align
    from harmon.retarget.retarget import expand, get_retargeter
    from harmon.retarget.shape_fit import fit_segments
    from harmon.retarget.targets import build_targets

    targets = align(build_targets(fit_segments(human, robot).human, robot))
    model = get_retargeter(robot).model
    frames = robot.spec.retarget_frames
    neutral = dict(zip(BASELINE_TASKS, robot.neutral_rotations([frames[n] for n in BASELINE_TASKS]), strict=True))
    tasks = {  # the project's task weights before this retargeter (knees 0.5), no swing-foot rules
        n: FrameTask(
            frames[n],
            position_cost=BASELINE_POSITION_COST[n],
            orientation_cost=BASELINE_ORIENTATION_COST.get(n, 0.0),
            lm_damping=1e-6,
        )
        for n in BASELINE_TASKS
    }
    posture = PostureTask(cost=1e-2)
    posture.set_target(pin.neutral(model))
    limits = [ConfigurationLimit(model), VelocityLimit(model)]
    dt = 1.0 / targets.fps
    q = pin.neutral(model)
    q[:3] = targets.positions["pelvis"][0]
    q[3:7] = pin.Quaternion(targets.rotations["pelvis"][0] @ neutral["pelvis"]).coeffs()
    configuration = pink.Configuration(model, model.createData(), q)
    out = np.empty((targets.num_frames, model.nq))
    for t in range(targets.num_frames):
        for name, task in tasks.items():
            rot = targets.rotations[name][t] @ neutral[name] if name in targets.rotations else np.eye(3)
            task.set_target(pin.SE3(rot, targets.positions[name][t]))
        for _ in range(BASELINE_ITERATIONS if t else 30):
            v = pink.solve_ik(
                configuration,
                [*tasks.values(), posture],
                dt,
                solver="daqp",
                limits=limits if t else limits[:1],
                safety_break=False,
            )
            configuration.integrate_inplace(v, dt)
        out[t] = configuration.q
    from harmon.retarget.ik import IkSolution

    solution = IkSolution(
        out, get_retargeter(robot).joint_names, (), np.zeros((len(out), 0, 3)), np.zeros((len(out), 0, 3, 3))
    )
    quat = xyzw_to_wxyz(out[:, 3:7])
    quat /= np.linalg.norm(quat, axis=1, keepdims=True)
    motion = robot.make_motion(human.fps, expand(robot, solution), out[:, :3], quat)
    return motion, targets


def measure(human, robot, method: str, repeat: int = 1) -> dict:
    from harmon.quality import assess
    from harmon.retarget import retarget

    seconds = np.inf
    for _ in range(repeat):  # the fastest of ``repeat`` runs: other work on the machine only slows
        cpu = time.process_time()
        if method == "harmon":
            result = retarget(human, robot)
            motion, targets = result.motion, result.targets
        else:
            motion, targets = pink_baseline(human, robot)
        seconds = min(seconds, time.process_time() - cpu)
    quality = assess(motion, human, targets=targets, robot=robot, collisions=False).metrics
    return {
        "frames": motion.num_frames,
        "seconds": seconds,
        "keypoint_cm": quality["tracking"]["keypoint_mean_cm"],
        "limb_deg": quality["tracking"]["limb_angle_mean_deg"],
        "sliding": quality["feet"]["sliding_share"],
        "contact": quality["feet"]["contact_frames"],
    }


PINK_MISSING = (
    "the pink baseline needs pin-pink, which Harmon itself does not use: pip install -e '.[bench]'"
    " (or pip install 'harmon[bench]'), or run with --no-baseline"
)


def _parse() -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    parser.add_argument("--robot", default="gr1t1")
    parser.add_argument("--clips", choices=["bandai", "all"], default="bandai")
    parser.add_argument("--repeat", type=int, default=3, help="timed runs per clip and method; the fastest counts")
    parser.add_argument("--no-baseline", action="store_true", help="time this retargeter only (no pink needed)")
    return parser.parse_args()


def _row(name: str, row: dict[str, dict]) -> str:
    h = row["harmon"]
    line = f"{name[:40]:40s} {h['frames']:6d} | {h['frames'] / h['seconds']:10.0f} {h['keypoint_cm']:5.2f} {h['limb_deg']:5.2f}"
    if "pink" in row:
        p = row["pink"]
        line += f" | {p['frames'] / p['seconds']:8.0f} {p['keypoint_cm']:5.2f} {p['limb_deg']:5.2f}"
    return line


def _add(total: dict, r: dict) -> None:
    total["frames"] += r["frames"]
    total["seconds"] += r["seconds"]
    total["kp"].append(r["keypoint_cm"])
    total["limb"].append(r["limb_deg"])
    total["slide"] += r["sliding"] * r["contact"]
    total["contact"] += r["contact"]


def main() -> int:
    args = _parse()
    methods = ("harmon",) if args.no_baseline else ("harmon", "pink")
    if "pink" in methods and importlib.util.find_spec("pink") is None:
        print(f"retarget_speed: {PINK_MISSING}", file=sys.stderr)
        return 2
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})

    from harmon.motion import load_motion
    from harmon.robots import load_robot

    robot = load_robot(args.robot)
    paths = clips(args.data, args.clips)
    humans = [load_motion(p) for p in paths]
    for method in methods:
        measure(humans[0], robot, method)  # warm-up: model building, imports
    totals = {m: {"frames": 0, "seconds": 0.0, "kp": [], "limb": [], "slide": 0.0, "contact": 0} for m in methods}
    header = f"{'clip':40s} {'frames':>6s} | {'harmon f/s':>10s} {'cm':>5s} {'deg':>5s}"
    print(header + (f" | {'pink f/s':>8s} {'cm':>5s} {'deg':>5s}" if "pink" in methods else ""))
    for path, human in zip(paths, humans, strict=True):
        row = {m: measure(human, robot, m, args.repeat) for m in methods}
        for m, r in row.items():
            _add(totals[m], r)
        print(_row(path.name, row))
    print()
    for m, t in totals.items():
        print(
            f"{m:7s}: {t['frames']} frames in {t['seconds']:.2f} CPU s = {t['frames'] / t['seconds']:.0f} frames/s on one core;"
            f" keypoint error {np.mean(t['kp']):.2f} cm, limb direction error {np.mean(t['limb']):.2f} deg (clip means),"
            f" sliding {100 * t['slide'] / max(t['contact'], 1):.1f} % of contact frames"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
