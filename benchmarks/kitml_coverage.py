"""How much of the KIT Motion-Language test captions the composer understands, and how fast it is.

    python benchmarks/kitml_coverage.py [TEXTS.tsv] [--no-synth] [--top 20]

Parses every caption (id, duration in s, text), synthesises it with the caption's duration (at most
the 60 s a generator makes, ``harmon.motion.generators.base.MAX_DURATION``), checks
that each motion is a valid human motion (finite, 22 joints, the requested length, feet on the
floor), and prints the share of captions with at least one understood action, the most common
unparsed phrases, the captions understood not at all, and parse / synthesis timings.
"""

from __future__ import annotations

import argparse
import csv
import time
from collections import Counter
from pathlib import Path

import numpy as np

from harmon.motion.generators.base import MAX_DURATION
from harmon.motion.generators.composer import ComposerGenerator, plan_motion
from harmon.skeleton import FOOT_JOINTS

ROOT = Path(__file__).resolve().parents[1]
DEFAULT = ROOT.parent / "shared" / "data" / "kitml" / "test_texts.tsv"


def read_captions(path: Path) -> list[tuple[str, float, str]]:
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f, delimiter="\t"))
    return [(r[0], min(float(r[1]), MAX_DURATION), r[2]) for r in rows[1:] if len(r) >= 3]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("texts", type=Path, nargs="?", default=DEFAULT)
    parser.add_argument("--no-synth", action="store_true", help="parse only")
    parser.add_argument("--top", type=int, default=20)
    parser.add_argument("--show-missed", type=int, default=15)
    args = parser.parse_args()
    captions = read_captions(args.texts)
    gen = ComposerGenerator()
    understood, unparsed, missed, invalid = 0, Counter(), [], []
    kinds: Counter = Counter()
    parse_s, synth_s, synth_len = 0.0, 0.0, 0.0
    for cid, seconds, text in captions:
        t0 = time.perf_counter()
        plan = plan_motion(text, seconds)
        parse_s += time.perf_counter() - t0
        body = [a.kind for a in plan.actions if a.kind != "idle"]
        if body or plan.head or plan.hands:
            understood += 1
        else:
            missed.append(text)
        kinds.update(body)
        unparsed.update(p.lower() for p in plan.unparsed)
        if args.no_synth:
            continue
        t0 = time.perf_counter()
        motion = gen.generate(text, duration=seconds, seed=0).human
        synth_s += time.perf_counter() - t0
        synth_len += motion.duration
        problem = _invalid(motion.joints, motion.fps, seconds)
        if problem:
            invalid.append((cid, text, problem))
    n = len(captions)
    print(f"captions: {n}")
    print(f"understood (at least one action or cue): {understood}/{n} = {100.0 * understood / max(n, 1):.1f} %")
    print(f"most common actions: {', '.join(f'{k} {v}' for k, v in kinds.most_common(15))}")
    print(f"top {args.top} unparsed phrases:")
    for phrase, count in unparsed.most_common(args.top):
        print(f"  {count:4d}  {phrase}")
    if missed:
        print(f"captions with nothing understood (first {args.show_missed} of {len(missed)}):")
        for text in missed[: args.show_missed]:
            print(f"  - {text}")
    print(f"parse + schedule: {1000.0 * parse_s / max(n, 1):.2f} ms per caption")
    if not args.no_synth:
        print(f"valid motions: {n - len(invalid)}/{n}")
        for cid, text, problem in invalid[:10]:
            print(f"  invalid {cid} {text!r}: {problem}")
        print(
            f"generate (parse + synthesis): {1000.0 * synth_s / max(n, 1):.1f} ms per caption, "
            f"{1000.0 * synth_s / max(synth_len, 1e-9) * 6.0:.1f} ms per 6 s of motion"
        )


def _invalid(joints: np.ndarray, fps: float, seconds: float) -> str:
    if not np.all(np.isfinite(joints)):
        return "non-finite joints"
    if joints.ndim != 3 or joints.shape[1:] != (22, 3):
        return f"shape {joints.shape}"
    expected = int(round(seconds * fps)) + 1
    if abs(joints.shape[0] - expected) > 1:
        return f"{joints.shape[0]} frames, expected {expected}"
    lowest = joints[:, list(FOOT_JOINTS), 2].min()
    if lowest < -0.02:
        return f"a foot {100 * -lowest:.1f} cm below the floor"
    return ""


if __name__ == "__main__":
    main()
