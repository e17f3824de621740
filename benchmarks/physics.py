"""Execution in physics (``harmon execute --sim``, free base): falls, predicates, path and
upper-body errors, speed.

    python benchmarks/physics.py [--out DIR] [--robots gr1t1,g1] [--sections support,dev,bandai,speed]
                                 [--limit N] [--json FILE] [--runs K] [--sigma DEG]

Sections:

- ``support``: what standing still on one foot takes from each robot's motors (placo's static
  gravity compensation, the centre of mass over the sole, the other foot lifted 3 cm);
- ``dev``: every prompt of ``shared/eval/dev_prompts.jsonl`` generated (library call, no
  rendering) and executed with the physics simulation; its own predicates evaluated on the
  simulated motion (``execute/sim/motion.npz``) and, for comparison, on the kinematic one;
- ``bandai``: the 23 Bandai-Namco clips retargeted (``harmon retarget``) onto the GR1T1 and executed;
- ``speed``: a 10 s stand and a 5 s walk pinned to one core (``sched_setaffinity``, as
  ``taskset -c 0``): simulated seconds per wall-clock and per CPU second;
- ``robustness`` (not in the default sections): jumps and walks (``ROBUST_TEXTS``) generated once
  each and executed as they are and ``--runs`` more times with every joint of the reference offset
  by a constant drawn from a normal distribution of ``--sigma`` degrees (seeded): how often a
  change of the reference as small as a retargeting change makes a motion fall.

``g1`` is the Unitree G1 spec written by ``harmon robot init`` from
``shared/robots/unitree_g1/g1_29dof_with_hand_rev_1_0.urdf`` into the output folder; ``g1-bent``
is the same spec with ``[execution.walking] knee_bend = 1.0``.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from harmon.evaluate import load_prompts
from harmon.evaluate.runner import evaluate_motion
from harmon.execute import execute_motion
from harmon.io.motion_file import load_robot_motion
from harmon.robots import load_robot

ROOT = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("HARMON_SHARED", ROOT.parent / "shared"))
G1_URDF = SHARED / "robots" / "unitree_g1" / "g1_29dof_with_hand_rev_1_0.urdf"
WALKS = ("walk", "turn", "step", "circle", "dash", "run")
ROBUST_TEXTS = (
    "a person jumps",
    "a person jumps twice",
    "a person jumps in place",
    "a person jumps forward",
    "a person walks forward",
    "a person waves with the right hand while walking forward",
)


def g1_specs(out: Path) -> dict[str, str]:
    """The G1 spec of ``harmon robot init`` and its bent-knee variant, written into ``out``."""
    folder = out / "g1_spec"
    folder.mkdir(parents=True, exist_ok=True)
    spec = folder / "g1.toml"
    if not spec.is_file():
        harmon = Path(sys.executable).with_name("harmon")
        subprocess.run([str(harmon), "robot", "init", str(G1_URDF), "--out", str(spec)], check=True)
    bent = folder / "g1_bent.toml"
    bent.write_text(spec.read_text() + "\n[execution.walking]\nknee_bend = 1.0\n")
    return {"g1": str(spec), "g1-bent": str(bent)}


def support_rows(robots: dict[str, str]) -> list[dict]:
    from harmon.execute.physics.control_model import build_control_model
    from harmon.execute.physics.single_support import one_foot_stance

    rows = []
    for label, name in robots.items():
        control = build_control_model(load_robot(name))
        for side in ("left", "right"):
            load = one_foot_stance(control, side)
            rows.append({"robot": label, **load.as_dict()})
            print(
                f"support {label:8s} on {side:5s}: {load.joint} {load.torque:.1f} N m = {load.ratio:.2f}x effort",
                flush=True,
            )
    return rows


def _sim_row(report: dict) -> dict:
    sim = report["sim"]
    return {
        "outcome": sim["outcome"],
        "fell": sim["fell"],
        "fall": sim["fall"],
        "walked_m": sim["walked_m"],
        "path_final_cm": sim["path_error_cm"]["final"],
        "path_worst_cm": sim["path_error_cm"]["worst"],
        "upper_rms_deg": sim["upper_body_rms_deg"],
        "departure": sim["departure"],
        "foot_slip_cm": sim["foot_slip_cm"],
        "torque_ratio_max": sim["torque_ratio_max"],
        "rtf": sim["real_time_factor"],
        "cpu_rtf": sim["cpu_real_time_factor"],
        "qp_fallbacks": sim["controller"]["qp_fallbacks"],
        "seconds": sim["duration_s"],
    }


def dev_rows(label: str, robot: str, out: Path, limit: int | None) -> list[dict]:
    from harmon.pipeline import generate

    model = load_robot(robot)
    keypoints = tuple(model.spec.keypoints)
    prompts = load_prompts(SHARED / "eval" / "dev_prompts.jsonl", keypoints)[:limit]
    rows = []
    for prompt in prompts:
        folder = out / label / prompt.id
        start = time.perf_counter()
        run = generate(prompt.text, folder, robot=model, render=False, force=True)
        result = execute_motion(run.motion, folder, robot=model, sim=True, video=False, force=True)
        sim_motion = load_robot_motion(result.files["sim_motion"])
        preds, contract = evaluate_motion(prompt, sim_motion, model)
        kinematic, _ = evaluate_motion(prompt, run.motion, model)
        row = {
            "robot": label,
            "id": prompt.id,
            "text": prompt.text,
            **_sim_row(result.report),
            "preds_sim": all(p.passed for p in preds),
            "preds_kinematic": all(p.passed for p in kinematic),
            "contract_sim": contract.passed,
            "contract_summary": contract.summary(),
            "wall_s": round(time.perf_counter() - start, 1),
        }
        rows.append(row)
        print(
            f"{label:8s} {prompt.id} {row['outcome'][:60]:60s} preds sim {row['preds_sim']!s:5s} "
            f"kin {row['preds_kinematic']!s:5s} contract {row['contract_sim']!s:5s} rtf {row['rtf']}",
            flush=True,
        )
    return rows


def bandai_rows(out: Path, limit: int | None) -> list[dict]:
    from harmon.pipeline import retarget_file

    clips = sorted((SHARED / "data" / "bandai").glob("*.bvh"))[:limit]
    model = load_robot("gr1t1")
    rows = []
    for clip in clips:
        name = clip.stem.replace("_normal_001", "")
        folder = out / "bandai" / name
        run = retarget_file(clip, folder, robot=model, force=True)
        try:
            result = execute_motion(run.motion, folder, robot=model, sim=True, video=False, force=True)
        except Exception as error:  # a measurement: record it and go on
            rows.append({"clip": name, "error": f"{type(error).__name__}: {error}"})
            print(f"bandai {name:40s} ERROR {error}", flush=True)
            continue
        row = {"clip": name, "walks": any(w in name for w in WALKS), **_sim_row(result.report)}
        rows.append(row)
        upper = row["upper_rms_deg"]
        arms = max(upper.get("left_arm", 0.0), upper.get("right_arm", 0.0))
        print(
            f"bandai {name:40s} {row['outcome'][:55]:55s} path {row['path_final_cm']:6.1f} cm arms {arms:5.2f} deg",
            flush=True,
        )
    return rows


def speed_rows() -> list[dict]:
    from tests.robot_motions import make_motion, standing_joints, straight_walk

    from harmon.execute.physics import simulate_physics
    from harmon.execute.plan import plan_execution

    os.sched_setaffinity(0, {0})
    rows = []
    for label, motion, robot in (
        ("gr1t1 stand 10 s", make_motion(standing_joints(300)), "gr1t1"),
        ("gr1t1 walk 5 s", straight_walk(0.4, seconds=5.0), "gr1t1"),
        ("gr1t2 walk 5 s", straight_walk(0.4, seconds=5.0), "gr1t2"),
    ):
        from harmon.types import RobotMotion

        model = load_robot(robot)
        motion = RobotMotion(robot, motion.fps, motion.joint_names, motion.joint_pos, motion.root_pos, motion.root_quat)
        report = simulate_physics(plan_execution(motion, model), model).report
        row = {
            "case": label,
            "simulated_s": report["duration_s"],
            "rtf": report["real_time_factor"],
            "cpu_rtf": report["cpu_real_time_factor"],
            "load": os.getloadavg()[0],
            "outcome": report["outcome"],
        }
        rows.append(row)
        print(
            f"speed {label:24s} {row['simulated_s']:5.1f} s simulated: {row['rtf']}x wall, {row['cpu_rtf']}x CPU "
            f"(load {row['load']:.1f}): {row['outcome']}",
            flush=True,
        )
    return rows


def robustness_rows(label: str, robot: str, out: Path, runs: int, sigma_deg: float) -> list[dict]:
    from harmon.execute.physics import simulate_physics
    from harmon.execute.plan import plan_execution
    from harmon.pipeline import generate
    from harmon.types import RobotMotion

    model = load_robot(robot)
    rows = []
    for k, text in enumerate(ROBUST_TEXTS):
        motion = generate(text, out / label / f"robust{k}", robot=model, render=False, force=True).motion
        outcomes = []
        for run in range(runs + 1):
            offset = np.radians(sigma_deg) * np.random.default_rng(run).standard_normal(motion.joint_pos.shape[1])
            joints = motion.joint_pos + (offset if run else 0.0)
            moved = RobotMotion(motion.robot, motion.fps, motion.joint_names, joints, motion.root_pos, motion.root_quat)
            outcomes.append(simulate_physics(plan_execution(moved, model), model).report["outcome"])
        falls = sum(o.startswith("fell") for o in outcomes)
        rows.append({"robot": label, "text": text, "runs": len(outcomes), "falls": falls, "outcomes": outcomes})
        print(
            f"robust {label:8s} {text[:50]:50s} falls {falls}/{len(outcomes)} (as generated: {outcomes[0][:40]})",
            flush=True,
        )
    return rows


def summary(results: dict) -> None:
    for label in {r["robot"] for r in results.get("dev", [])}:
        rows = [r for r in results["dev"] if r["robot"] == label]
        standing = [r for r in rows if not r["walked_m"] or r["walked_m"] < 0.2]
        arms = [max(r["upper_rms_deg"].get("left_arm", 0), r["upper_rms_deg"].get("right_arm", 0)) for r in standing]
        print(
            f"{label}: {sum(not r['fell'] for r in rows)}/{len(rows)} without a fall, "
            f"{sum(r['preds_sim'] for r in rows)} predicates hold on sim/motion.npz "
            f"({sum(r['preds_kinematic'] for r in rows)} on the kinematic motion), "
            f"contract {sum(r['contract_sim'] for r in rows)}/{len(rows)}, "
            f"standing arms RMS max {max(arms, default=0):.2f} deg"
        )
    clips = [r for r in results.get("bandai", []) if "error" not in r]
    if clips:
        walks = [r for r in clips if r["walks"]]
        print(
            f"bandai: {sum(not r['fell'] for r in clips)}/{len(clips)} without a fall; "
            f"walks and turns {sum(not r['fell'] for r in walks)}/{len(walks)}"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("/tmp/harmon_physics_bench"))
    parser.add_argument("--robots", default="gr1t1,g1")
    parser.add_argument("--sections", default="support,dev,bandai,speed")
    parser.add_argument("--limit", type=int, default=None, help="first N prompts / clips only")
    parser.add_argument("--json", type=Path, default=None)
    parser.add_argument("--runs", type=int, default=4, help="robustness: perturbed runs per motion")
    parser.add_argument("--sigma", type=float, default=0.3, help="robustness: joint offsets' standard deviation [deg]")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    sys.path.insert(0, str(ROOT))
    names = {"gr1t1": "gr1t1", "gr1t2": "gr1t2", **g1_specs(args.out)}
    robots = {label: names[label] for label in args.robots.split(",")}
    sections = args.sections.split(",")
    results: dict[str, list] = {}
    if "support" in sections:
        results["support"] = support_rows({**robots, "gr1t2": "gr1t2"})
    if "dev" in sections:
        results["dev"] = [
            row for label, robot in robots.items() for row in dev_rows(label, robot, args.out, args.limit)
        ]
    if "bandai" in sections:
        results["bandai"] = bandai_rows(args.out, args.limit)
    if "speed" in sections:
        results["speed"] = speed_rows()
    if "robustness" in sections:
        results["robustness"] = [
            row
            for label, robot in robots.items()
            for row in robustness_rows(label, robot, args.out, args.runs, args.sigma)
        ]
    summary(results)
    if args.json:
        args.json.write_text(
            json.dumps(results, indent=1, default=lambda v: v.tolist() if isinstance(v, np.ndarray) else str(v))
        )


if __name__ == "__main__":
    main()
