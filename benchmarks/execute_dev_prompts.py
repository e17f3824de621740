"""The execution stage on every evaluation prompt: path reproduction, envelope, collisions, simulation.

    python benchmarks/execute_dev_prompts.py [PROMPTS.jsonl] [--out DIR] [--video] [--rate 50]

For every prompt: ``harmon generate`` (library call, no rendering), then ``execute_motion`` with the
MuJoCo simulation. Prints one row per prompt and the acceptance checks of the execution issue:

- integrating locomotion.json reproduces the pelvis path within 10 cm and the heading within 10 deg;
- zero exported limit violations (and the dry-run backend saw no problem);
- arm tracking error in simulation <= 5 deg RMS;
- self-collision frames reported.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np

from harmon.execute import execute_motion
from harmon.execute.exporters import read_locomotion
from harmon.execute.locomotion import integrate_commands, path_error
from harmon.execute.simulate import SimConfig
from harmon.pipeline import generate
from harmon.robots import load_robot

ROOT = Path(__file__).resolve().parents[1]


def _row(prompt: dict, out: Path, rate: float, video: bool) -> dict:
    start = time.perf_counter()
    robot = load_robot("gr1t1")
    run = generate(prompt["text"], out, robot=robot, render=False)
    t_gen = time.perf_counter() - start
    # the kinematic playback: arm tracking with the pelvis on its path (benchmarks/physics.py runs the robot on its feet)
    welded = SimConfig(base="welded")
    result = execute_motion(run.motion, out, robot=robot, rate=rate, sim=True, video=video, sim_config=welded)
    t_exec = time.perf_counter() - start - t_gen
    # the check reads the exported file, as a user of locomotion.json would
    file_rate, commands, begin, segments = read_locomotion(result.files["locomotion"])
    pos, yaw = path_error(integrate_commands(commands, file_rate, begin), result.plan.locomotion.target)
    rep = result.report
    sim = rep["simulation"]["tracking_rms_deg"]
    stands = rep["balance"]["standing_segments"]
    com = [s["com_margin_min_cm"] for s in stands if s["com_margin_min_cm"] is not None]
    zmp = [s["zmp_margin_min_cm"] for s in stands if s["zmp_margin_min_cm"] is not None]
    return {
        "id": prompt["id"],
        "text": prompt["text"],
        "seconds_motion": round(run.motion.duration, 2),
        "seconds_exec": rep["safety"]["time_scaling"]["execution_duration_s"],
        "slowdown": rep["safety"]["time_scaling"]["max_slowdown"],
        "walk_segments": sum(1 for s in segments if s.mode == "walk"),
        "path_cm": 100 * pos,
        "heading_deg": yaw,
        "input_violations": len(rep["safety"]["input_violations"]),
        "clamped_joints": len(rep["safety"]["repairs"]),
        "exported_violations": len(rep["safety"]["exported_violations"]),
        "dry_run_problems": rep["backend"]["problems"],
        "arm_rms_deg": max(sim["left_arm"], sim["right_arm"]),
        "rms_deg": sim,
        "collision_frames": rep["self_collisions"]["frames_in_collision"],
        "collision_parts": sorted(rep["self_collisions"]["frames_by_parts"]),
        "frames_checked": rep["self_collisions"]["frames_checked"],
        "com_margin_min_cm": min(com) if com else None,
        "zmp_margin_min_cm": min(zmp) if zmp else None,
        "t_generate": t_gen,
        "t_execute": t_exec,
        "execute_stages_s": rep["stages_s"],
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("prompts", type=Path, nargs="?", default=ROOT.parent / "shared" / "eval" / "dev_prompts.jsonl")
    parser.add_argument(
        "--out", type=Path, default=None, help="keep every prompt's folder here (default: a temporary folder)"
    )
    parser.add_argument("--video", action="store_true", help="render the simulation videos too")
    parser.add_argument("--rate", type=float, default=50.0)
    parser.add_argument("--json", type=Path, default=None, help="write the rows as JSON here")
    args = parser.parse_args()
    prompts = [json.loads(line) for line in args.prompts.read_text().splitlines() if line.strip()]
    rows = []
    header = (
        f"{'id':4s} {'text':46s} {'T s':>5s} {'exec':>5s} {'slow':>5s} {'walk':>4s} {'path cm':>7s} {'hdg deg':>7s}"
        f" {'in-viol':>7s} {'clamp':>5s} {'out-viol':>8s} {'arm RMS':>7s} {'coll fr':>7s} {'CoM cm':>6s} {'ZMP cm':>6s}"
    )
    print(header)
    with tempfile.TemporaryDirectory() as tmp:
        base = args.out or Path(tmp)
        for prompt in prompts:
            r = _row(prompt, base / prompt["id"], args.rate, args.video)
            rows.append(r)
            com = "-" if r["com_margin_min_cm"] is None else f"{r['com_margin_min_cm']:.1f}"
            zmp = "-" if r["zmp_margin_min_cm"] is None else f"{r['zmp_margin_min_cm']:.1f}"
            print(
                f"{r['id']:4s} {r['text'][:46]:46s} {r['seconds_motion']:5.1f} {r['seconds_exec']:5.1f} {r['slowdown']:5.2f}"
                f" {r['walk_segments']:4d} {r['path_cm']:7.2f} {r['heading_deg']:7.2f} {r['input_violations']:7d}"
                f" {r['clamped_joints']:5d} {r['exported_violations'] + r['dry_run_problems']:8d} {r['arm_rms_deg']:7.2f}"
                f" {r['collision_frames']:3d}/{r['frames_checked']:<3d} {com:>6s} {zmp:>6s}",
                flush=True,
            )
    n = len(rows)
    path_ok = sum(r["path_cm"] <= 10.0 and r["heading_deg"] <= 10.0 for r in rows)
    env_ok = sum(r["exported_violations"] == 0 and r["dry_run_problems"] == 0 for r in rows)
    arm_ok = sum(r["arm_rms_deg"] <= 5.0 for r in rows)
    collided = [f"{r['id']} ({', '.join(r['collision_parts'])})" for r in rows if r["collision_frames"]]
    print()
    print(
        f"path within 10 cm and heading within 10 deg: {path_ok}/{n}  (worst {max(r['path_cm'] for r in rows):.2f} cm, {max(r['heading_deg'] for r in rows):.2f} deg)"
    )
    print(f"zero exported limit violations:              {env_ok}/{n}")
    print(
        f"arm tracking <= 5 deg RMS in simulation:     {arm_ok}/{n}  (worst {max(r['arm_rms_deg'] for r in rows):.2f} deg, median {np.median([r['arm_rms_deg'] for r in rows]):.2f})"
    )
    print(f"prompts with self-collision frames:          {len(collided)}/{n}  {'; '.join(collided)}")
    print(
        f"execute seconds per prompt: median {np.median([r['t_execute'] for r in rows]):.2f}, max {max(r['t_execute'] for r in rows):.2f}"
    )
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1) + "\n")


if __name__ == "__main__":
    main()
