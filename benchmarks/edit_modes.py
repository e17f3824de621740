"""The editing stage on an evaluation prompt file: pass counts per mode, and its cost per prompt.

    python benchmarks/edit_modes.py [PROMPTS.jsonl] [--modes none,harmon,...] [--llm offline]

For every prompt: generate with the composer, retarget, then edit in each mode ("none" is the
retargeted motion without editing) and evaluate the prompt's predicates and the output contract.
Prints a pass/fail table per mode, the totals, and the editing seconds per prompt.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from harmon.edit import MODES, edit_motion
from harmon.evaluate.prompts import load_prompts
from harmon.evaluate.runner import evaluate_motion
from harmon.motion.generators import get_generator
from harmon.retarget import retarget
from harmon.robots import load_robot

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("prompts", type=Path, nargs="?", default=ROOT.parent / "shared" / "eval" / "dev_prompts.jsonl")
    parser.add_argument("--modes", default="none," + ",".join(MODES))
    parser.add_argument("--llm", default="offline")
    parser.add_argument("--llm-base-url", default=None)
    parser.add_argument("--primitives", default="fixed")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    modes = [m.strip() for m in args.modes.split(",") if m.strip()]
    robot = load_robot("gr1t1")
    generator = get_generator("composer")
    prompts = load_prompts(args.prompts, tuple(robot.spec.keypoints))
    passed = {m: 0 for m in modes}
    seconds = {m: 0.0 for m in modes}
    print(f"{'id':5s} {'text':52s} " + " ".join(f"{m[:14]:>14s}" for m in modes))
    with tempfile.TemporaryDirectory() as tmp:
        for prompt in prompts:
            generated = generator.generate(prompt.text, seed=args.seed)
            result = retarget(generated.human, robot)
            cells = []
            for mode in modes:
                start = time.perf_counter()
                if mode == "none":
                    motion = result.motion
                else:
                    motion = edit_motion(
                        result.motion,
                        text=prompt.text,
                        robot=robot,
                        out_dir=Path(tmp) / prompt.id / mode,
                        llm=args.llm,
                        base_url=args.llm_base_url,
                        mode=mode,
                        primitives=args.primitives,
                        retarget=result,
                        cues=generated.cues,  # as harmon generate hands them over
                    ).motion
                seconds[mode] += time.perf_counter() - start
                preds, contract = evaluate_motion(prompt, motion, robot)
                ok = all(p.passed for p in preds) and contract.passed
                passed[mode] += ok
                cells.append("pass" if ok else ("FAIL contract" if all(p.passed for p in preds) else "FAIL"))
            print(f"{prompt.id:5s} {prompt.text[:52]:52s} " + " ".join(f"{c:>14s}" for c in cells))
    n = len(prompts)
    print(f"{'':5s} {'passed':52s} " + " ".join(f"{f'{passed[m]}/{n}':>14s}" for m in modes))
    print(f"{'':5s} {'edit seconds per prompt':52s} " + " ".join(f"{seconds[m] / n:>14.2f}" for m in modes))


if __name__ == "__main__":
    main()
