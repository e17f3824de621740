"""Every KIT-ML test caption through the whole pipeline, checked against the output contract.

    python benchmarks/kitml_contract.py [--data ../shared/data] [--jobs 2] [--limit N]

Runs ``harmon.pipeline.generate`` (composer, offline editing, no rendering) on each caption with its
duration and checks the robot motion with ``harmon.evaluate.check_contract``; prints the share that
passes, the failures with their violated checks, and the time per caption.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from collections import Counter
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _one(args: tuple[str, str, float]) -> tuple[str, str, list[str], float]:
    from harmon.evaluate import check_contract
    from harmon.pipeline import generate
    from harmon.robots import load_robot

    cid, text, duration = args
    start = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        try:
            robot = load_robot("gr1t1")
            result = generate(text, Path(tmp) / "out", robot=robot, duration=duration, render=False)
            failed = check_contract(result.motion, robot).checks_failed()
        except Exception as exc:  # a crash is a failure to report, not to hide
            failed = [f"error: {type(exc).__name__}: {exc}"]
    return cid, text, list(failed), time.perf_counter() - start


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--limit", type=int, default=0)
    args = parser.parse_args()
    rows = []
    for line in (args.data / "kitml" / "test_texts.tsv").read_text().splitlines():
        parts = line.split("\t")
        if len(parts) >= 3 and parts[1].replace(".", "", 1).isdigit():
            rows.append((parts[0], parts[2], min(max(float(parts[1]), 1.0), 30.0)))
    if args.limit:
        rows = rows[: args.limit]
    start = time.perf_counter()
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        results = list(pool.map(_one, rows, chunksize=8))
    wall = time.perf_counter() - start
    failures = [r for r in results if r[2]]
    print(f"captions: {len(results)}")
    print(f"meet the output contract: {len(results) - len(failures)}/{len(results)}")
    print(f"violated checks: {dict(Counter(c for r in failures for c in r[2]))}")
    for cid, text, failed, _ in failures[:20]:
        print(f"  {cid} {text[:70]!r}: {', '.join(failed)}")
    print(f"seconds per caption: {sum(r[3] for r in results) / len(results):.2f} (wall {wall:.0f} s, {args.jobs} jobs)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
