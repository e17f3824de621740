"""How fast ``harmon export`` writes each format, on a synthetic GR1 clip and on a retargeted dataset.

    python benchmarks/export_speed.py [--seconds 10] [--batch OUT_OF_HARMON_RETARGET] [--jobs 2]

One clip: a GR1 turning on a quarter circle while waving, ``--seconds`` long at 30 fps, exported
to every format at the format's default rate; the fastest of three runs, in seconds and output
frames per second (the process is warm: the robot model is loaded once). With ``--batch``, the
whole dataset is exported to mjlab serially and on ``--jobs`` local processes, wall time each.
Timings on a shared machine are noisy: the load average is printed beside them.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the tests' synthetic motions

FORMATS = ("mjlab", "beyondmimic", "holosoma", "protomotions", "gmr", "csv")


def one_clip(seconds: float) -> None:
    from tests.export_cases import export, motion_folder, turning_wave

    from harmon.robots import load_robot

    robot = load_robot("gr1t1")
    with tempfile.TemporaryDirectory() as tmp:
        folder = motion_folder(Path(tmp) / "wave", turning_wave(fps=30.0, seconds=seconds))
        for name in FORMATS:
            best, frames = float("inf"), 0
            for k in range(3):
                start = time.perf_counter()
                result = export(folder, Path(tmp) / f"{name}{k}", name, robot=robot)
                best, frames = min(best, time.perf_counter() - start), result.frames
            print(f"{name:13s} {frames:5d} frames  {best:6.3f} s  {frames / best:8.0f} frames/s")


def dataset(batch: Path, jobs: int) -> None:
    from tests.export_cases import export

    with tempfile.TemporaryDirectory() as tmp:
        for n in (1, jobs):
            start = time.perf_counter()
            result = export(batch, Path(tmp) / f"jobs{n}", "mjlab", jobs=n)
            seconds = time.perf_counter() - start
            print(f"mjlab dataset, --jobs {n}: {len(result.clips)} clips, {result.frames} frames in {seconds:.1f} s")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--batch", type=Path, default=None)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} CPUs")
    one_clip(args.seconds)
    if args.batch is not None:
        dataset(args.batch, args.jobs)


if __name__ == "__main__":
    main()
