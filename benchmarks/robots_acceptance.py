"""Acceptance of robots that are not a GR1: gr2t2, gr3 and the Unitree G1 spec from ``harmon robot init``.

    python benchmarks/robots_acceptance.py [--data ../shared/data] [--eval ../shared/eval/dev_prompts.jsonl]
                                           [--out out/robots_acceptance] [--jobs 2] [--no-eval]

Per robot: the six Bandai clips of ``robots_acceptance.jsonl`` retargeted (meaning predicates,
joint-limit and velocity-limit violations, the lowest sole point, mean keypoint error) and the
three ``harmon generate`` prompts (their predicates and the output contract); then
``harmon eval`` of the dev prompts on gr3. Prints the tables and writes OUT/results.json.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
CASES = Path(__file__).with_name("robots_acceptance.jsonl")
G1 = ROOT.parent / "shared" / "robots" / "unitree_g1" / "g1_29dof_with_hand_rev_1_0.urdf"


def violations(robot, motion) -> tuple[int, int]:
    """(position, velocity) limit violations, counted over frames x joints."""
    q = robot.reorder(motion)
    pos = int(np.sum((q < robot.lower - 1e-6) | (q > robot.upper + 1e-6)))
    vel = int(np.sum(np.abs(np.diff(q, axis=0)) * motion.fps > robot.velocity + 1e-6))
    return pos, vel


def cases(robot, kind: str) -> list:
    from harmon.evaluate.prompts import load_prompts

    ids = {json.loads(line)["id"] for line in CASES.read_text().splitlines() if json.loads(line)["kind"] == kind}
    return [p for p in load_prompts(CASES, tuple(robot.spec.keypoints)) if p.id in ids]


def clip_rows(robot, data: Path) -> list[dict]:
    from harmon.evaluate.runner import evaluate_motion
    from harmon.kinematics import MotionKinematics
    from harmon.motion import load_motion
    from harmon.retarget import retarget

    rows = []
    for case in cases(robot, "clip"):
        clip = sorted((data / "bandai").glob(f"dataset-*_{case.id}_normal_*.bvh"))[0]
        start = time.perf_counter()
        result = retarget(load_motion(clip), robot)
        preds, _ = evaluate_motion(case, result.motion, robot)
        pos, vel = violations(robot, result.motion)
        rows.append(
            {
                "clip": case.id,
                "meaning": all(p.passed for p in preds),
                "measured": [p.summary() for p in preds],
                "limit_violations": pos,
                "velocity_violations": vel,
                "lowest_sole_cm": round(100 * float(MotionKinematics.of(result.motion, robot).sole_height.min()), 2),
                "keypoint_error_cm": round(result.report["keypoint_error"]["mean_cm"], 2),
                "seconds": round(time.perf_counter() - start, 2),
            }
        )
    return rows


def generate_rows(robot, out: Path) -> list[dict]:
    from harmon.evaluate.runner import evaluate_motion
    from harmon.pipeline import generate

    rows = []
    for case in cases(robot, "generate"):
        result = generate(case.text, out / case.id, robot=robot, render=False)
        preds, contract = evaluate_motion(case, result.motion, robot)
        rows.append(
            {
                "prompt": case.text,
                "passed": all(p.passed for p in preds) and contract.passed,
                "measured": [p.summary() for p in preds],
                "contract": contract.summary(),
            }
        )
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    parser.add_argument("--eval", type=Path, default=ROOT.parent / "shared" / "eval" / "dev_prompts.jsonl")
    parser.add_argument("--out", type=Path, default=ROOT / "out" / "robots_acceptance")
    parser.add_argument("--jobs", type=int, default=1, help="worker processes for the eval run")
    parser.add_argument("--no-eval", action="store_true", help="skip the dev-prompt eval on gr3")
    args = parser.parse_args()

    from harmon.cli import main as harmon
    from harmon.evaluate.runner import EvalOptions, run_eval
    from harmon.robots import load_robot

    args.out.mkdir(parents=True, exist_ok=True)
    g1_spec = args.out / "g1" / "spec.toml"
    if harmon(["robot", "init", str(G1), "--out", str(g1_spec), "--name", "g1"]) != 0:
        return 1
    results: dict = {"robots": {}}
    for label, arg in (("gr2t2", "gr2t2"), ("gr3", "gr3"), ("g1 (init)", str(g1_spec))):
        robot = load_robot(arg)
        clips = clip_rows(robot, args.data)
        prompts = generate_rows(robot, args.out / "generate" / robot.spec.name)
        results["robots"][label] = {"clips": clips, "generate": prompts}
        print(f"\n{label}: clip | meaning | limit viol. | velocity viol. | lowest sole cm | mean keypoint error cm")
        for r in clips:
            print(
                f"  {r['clip']:20s} {'ok' if r['meaning'] else 'FAIL':4s} {r['limit_violations']:3d} "
                f"{r['velocity_violations']:3d} {r['lowest_sole_cm']:6.2f} {r['keypoint_error_cm']:5.2f}"
            )
        print(f"  mean keypoint error over the clips: {np.mean([r['keypoint_error_cm'] for r in clips]):.2f} cm")
        for r in prompts:
            print(f"  generate {'ok' if r['passed'] else 'FAIL'}: {r['prompt']} ({'; '.join(r['measured'])})")
    if not args.no_eval:
        run = run_eval(
            args.eval, args.out / "eval_gr3", EvalOptions(robot="gr3", jobs=args.jobs), robot=load_robot("gr3")
        )
        failed = [(r.id, r.failure()) for r in run.results if not r.passed]
        results["eval_gr3"] = {**run.summary(), "failed": failed}
        print(f"\nharmon eval dev prompts on gr3: {run.passed}/{len(run.results)} passed; failed: {failed}")
    (args.out / "results.json").write_text(json.dumps(results, indent=2) + "\n")
    ok = all(
        r["meaning"] and not r["limit_violations"] and not r["velocity_violations"] and r["lowest_sole_cm"] > -2.0
        for v in results["robots"].values()
        for r in v["clips"]
    )
    ok &= all(r["passed"] for v in results["robots"].values() for r in v["generate"])
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
