"""The shared dev prompts through ``harmon generate`` and ``harmon check``, with the dynamics filter and without.

    python benchmarks/dev_prompts_check.py [--robot gr1t1] [--dynamics on off] [--only d05 ...] [--out DIR]

Each prompt is generated as the command makes it (composer, offline editing, no rendering) once per
``--dynamics`` value; the quality ``report.json`` records is what ``harmon check`` says of the
written motion. One line per prompt and setting: the checks that fail, the share of frames in
self-collision [%], the external force the motion needs [% of body weight, mean], the share of
contact frames whose ZMP leaves the support polygon [%], the largest joint-acceleration-spike share
[%], and the seconds of the dynamics stage (the filter). Then, per setting, the prompts that pass
every check and the total seconds of the dynamics stage and of the whole run.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PROMPTS = ROOT.parent / "shared" / "eval" / "dev_prompts.jsonl"


def run_one(text: str, dynamics: str, robot, out: Path) -> dict:
    """What report.json says of the generated motion, with the wall time of the run."""
    from harmon.dynamics import DynamicsConfig
    from harmon.pipeline import generate

    start = time.perf_counter()
    generate(text, out, robot=robot, render=False, dynamics=DynamicsConfig(dynamics=dynamics), force=True)  # type: ignore[arg-type]
    took = time.perf_counter() - start
    report = json.loads((out / "report.json").read_text())
    quality = report["quality"]
    return {
        "failed": [c["metric"] for c in quality["checks"] if c["passed"] is False],
        "collision_pct": 100 * quality["collision"]["share"],
        "force_pct": quality["dynamics"]["external_force_mean_pct"],
        "zmp_pct": 100 * quality["dynamics"]["zmp_outside_share"],
        "spike_pct": 100 * quality["joints"]["acceleration_spike_share"],
        "dynamics_s": report["stages_s"].get("dynamics", 0.0),
        "retarget_s": report["stages_s"]["retarget"],
        "pairs": quality["collision"]["pairs"][:3],
        "seconds": took,
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--robot", default="gr1t1")
    parser.add_argument("--dynamics", nargs="+", default=["on", "off"], choices=["on", "off"])
    parser.add_argument("--only", nargs="*", help="prompt ids (default: all)")
    parser.add_argument("--out", type=Path, help="keep the outputs here")
    parser.add_argument("--json", type=Path, help="write the rows here")
    args = parser.parse_args()
    if not PROMPTS.is_file():
        print(f"no dev prompts at {PROMPTS}", file=sys.stderr)
        return 2

    from harmon.robots import load_robot

    robot = load_robot(args.robot)
    prompts = [json.loads(line) for line in PROMPTS.read_text().splitlines() if line.strip()]
    prompts = [p for p in prompts if not args.only or p["id"] in args.only]
    rows: list[dict] = []
    with tempfile.TemporaryDirectory() as tmp:
        base = args.out or Path(tmp)
        for p in prompts:
            for dynamics in args.dynamics:
                r = run_one(p["text"], dynamics, robot, base / f"{p['id']}_{dynamics}")
                rows.append({"id": p["id"], "text": p["text"], "dynamics": dynamics, **r})
                fails = ", ".join(r["failed"]) or "-"
                print(
                    f"{p['id']} {dynamics:3s} {p['text'][:40]:40s} coll {r['collision_pct']:5.1f} %"
                    f" force {r['force_pct']:5.2f} % zmp {r['zmp_pct']:5.1f} % spike {r['spike_pct']:4.1f} %"
                    f" filter {r['dynamics_s']:5.2f} s run {r['seconds']:5.1f} s | fails: {fails}",
                    flush=True,
                )
    print()
    for dynamics in args.dynamics:
        mine = [r for r in rows if r["dynamics"] == dynamics]
        passed = sum(not r["failed"] for r in mine)
        filt, ik = sum(r["dynamics_s"] for r in mine), sum(r["retarget_s"] for r in mine)
        total = sum(r["seconds"] for r in mine)
        print(
            f"dynamics {dynamics}: {passed} / {len(mine)} pass every check; retargeting {ik:.1f} s,"
            f" dynamics stage {filt:.1f} s, runs {total:.1f} s"
        )
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
