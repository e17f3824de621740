"""Human-motion import speed on the shared clips (BVH parsing + FK, HumanML3D feature recovery).

    python benchmarks/motion_import.py [--data ../shared/data] [--repeat 5]

Prints, per clip, frames, seconds of motion and the best-of-N import time, and the BVH import time
per 10 s of motion (the target is well under 0.5 s).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from harmon.motion import load_motion

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    paths = sorted((args.data / "bandai").glob("*.bvh")) + sorted((args.data / "humanml3d").glob("*.bvh"))
    paths += sorted((args.data / "humanml3d").glob("0*_*.npy"))
    bvh_seconds, bvh_motion = 0.0, 0.0
    print(f"{'clip':48s} {'frames':>6s} {'motion s':>8s} {'import ms':>9s}")
    for path in paths:
        best = float("inf")
        for _ in range(args.repeat):
            start = time.perf_counter()
            motion = load_motion(path)
            best = min(best, time.perf_counter() - start)
        print(f"{path.name:48s} {motion.num_frames:6d} {motion.duration:8.2f} {best * 1e3:9.2f}")
        if path.suffix == ".bvh":
            bvh_seconds += best
            bvh_motion += motion.duration
    print(f"BVH import: {bvh_seconds / bvh_motion * 10:.3f} s per 10 s of motion")


if __name__ == "__main__":
    main()
