"""Rendering speed: frames per second of the offscreen renderer, and a 6 s motion end to end.

    python benchmarks/render_speed.py [--size 480] [--seconds 6] [--fps 30] [--repeats 3]

A synthetic motion (walking forward while turning, waving the right arm, curling the left
fingers) is rendered twice:

1. frames only: ``MotionRenderer.render_frame`` over every video frame in one thread (the model is
   built once, before timing); reports frames/s (best and median of ``--repeats`` passes);
2. end to end: ``render_motion`` into a temporary folder (4 labelled frames, frames.png, H.264
   video.mp4 at ``--fps``), drawn by the process-wide pool of render threads; the first pass
   builds the pool's renderers (shown as "cold"), later passes reuse them; reports seconds;
3. ``--compare``: the same end-to-end render with one renderer in the calling thread
   (``workers=1``, a new renderer each time: the way every render was made before the pool).

Target at 480x480 on the 2-core CPU machine: a 6 s motion at 30 fps in <= 3 s. Wall times
depend on what else runs: each end-to-end line also gives the CPU seconds spent (all threads and
the encoder), which do not; on an idle machine the wall time is at least CPU / cores.
Prints which OpenGL backend and renderer drew the frames, the render threads and the load.
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")


def demo_motion(robot, seconds: float, fps: float):
    t = np.arange(int(round(seconds * fps)) + 1) / fps
    q = np.zeros((len(t), len(robot.joint_names)))
    q[:, robot.index("left_shoulder_roll_joint")] = 0.3
    q[:, robot.index("right_shoulder_roll_joint")] = -0.3
    q[:, robot.index("right_shoulder_pitch_joint")] = -2.0 * np.sin(np.pi * t / seconds) ** 2
    q[:, robot.index("right_elbow_pitch_joint")] = -0.8 + 0.5 * np.sin(2 * np.pi * t)
    q[:, robot.index("left_hip_pitch_joint")] = 0.3 * np.sin(2 * np.pi * t)
    q[:, robot.index("right_hip_pitch_joint")] = -0.3 * np.sin(2 * np.pi * t)
    for joint in robot.spec.groups["left_hand"][2:]:
        q[:, robot.index(joint)] = 1.2 * np.sin(np.pi * t / seconds) ** 2
    yaw = 0.25 * t
    quat = np.column_stack([np.cos(yaw / 2), 0 * t, 0 * t, np.sin(yaw / 2)])
    root = np.column_stack([0.3 * t, 0 * t, np.full(len(t), 0.923)])
    return robot.make_motion(fps, q, root, quat, text="benchmark", source="benchmarks/render_speed.py")


def _children_cpu() -> float:
    """[s] CPU time of finished child processes (the video encoder)."""
    import resource

    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def gl_renderer_name() -> str:
    try:
        from OpenGL import GL

        return GL.glGetString(GL.GL_RENDERER).decode()
    except Exception:
        return "unknown"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--size", type=int, default=480)
    parser.add_argument("--seconds", type=float, default=6.0)
    parser.add_argument("--fps", type=float, default=30.0)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--robot", default="gr1t1")
    parser.add_argument("--compare", action="store_true", help="also time one renderer in the calling thread")
    args = parser.parse_args()

    from harmon.render import MotionRenderer, render_motion
    from harmon.render.pool import default_workers
    from harmon.robots import load_robot

    robot = load_robot(args.robot)
    motion = demo_motion(robot, args.seconds, args.fps)
    n = motion.num_frames

    stamp = time.perf_counter()
    renderer = MotionRenderer(robot, size=args.size)
    build = time.perf_counter() - stamp
    triangles = int(renderer.model.mesh_facenum.sum())
    track = renderer.camera_track(motion)
    renderer.render_frame(motion, 0, track=track)  # warm-up
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    print(
        f"MUJOCO_GL={os.environ.get('MUJOCO_GL')}  GL renderer: {gl_renderer_name()}  cores: {os.cpu_count()}  "
        f"render threads: {default_workers()}  load average: {load}"
    )
    print(f"model build {build:.2f} s, {triangles} visual triangles, {args.size}x{args.size} px, {n} frames")
    rates = []
    for _ in range(args.repeats):
        stamp = time.perf_counter()
        for k in range(n):
            renderer.render_frame(motion, k, track=track)
        rates.append(n / (time.perf_counter() - stamp))
    renderer.close()
    print(f"frames only: {max(rates):.1f} frames/s best, {statistics.median(rates):.1f} median (target >= 20)")

    def end_to_end(label: str, repeats: int, **options) -> None:
        totals, cpus = [], []
        for _ in range(repeats):
            cpu0 = time.process_time() + _children_cpu()
            with tempfile.TemporaryDirectory() as tmp:
                result = render_motion(motion, Path(tmp), size=args.size, fps=args.fps, **options)
            cpus.append(time.process_time() + _children_cpu() - cpu0)
            totals.append(result.seconds)
        best = min(totals, key=lambda s: s["total"])
        parts = ", ".join(f"{k} {v:.2f} s" for k, v in best.items())
        print(
            f"{label}: render_motion of a {args.seconds:g} s motion at {args.fps:g} fps "
            f"({result.video_frames} video frames): {best['total']:.2f} s best, "
            f"{statistics.median(s['total'] for s in totals):.2f} s median (target <= 3 s); "
            f"CPU {min(cpus):.2f} s (all threads and the encoder); best run: {parts}"
        )

    end_to_end("cold pool", 1)
    end_to_end("pool", args.repeats)
    if args.compare:
        end_to_end("one renderer, this thread", args.repeats, workers=1)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
