"""The editing stage's critical path against a model that takes ``--latency`` seconds per answer.

    python benchmarks/agent_round_trips.py [--latency 2] [--repeats 1]

A real chat-completions server on 127.0.0.1 (``tests/chat_server.py``) answers every request
after ``--latency`` seconds with scripted answers; the editing stage runs on a retargeted arm
raise as it does for a real vision-language model (frames rendered for every judge). Two cases:
the judge is satisfied after one adjustment (one round), or never (two rounds, the worst case).

For each: the requests sent, the longest chain of requests each sent after the previous was
answered (round trips on the critical path), and the editing time in seconds and in units of
``--latency``. Target (issue 13): one round <= 4 round trips, two rounds <= 6.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the tests' chat server and test body


def run_case(judges: list[bool], latency: float, robot, raised) -> dict:
    from tests.chat_server import ChatServer
    from tests.test_edit_loop import TEXT, script_for

    from harmon.edit import edit_motion

    os.environ["HARMON_LLM_API_KEY"] = "sk-benchmark"
    with ChatServer(script_for(judges, {1: "move_up", 2: "move_up"}, every=latency)) as server:
        with tempfile.TemporaryDirectory() as out:
            start = time.perf_counter()
            edit_motion(
                raised.motion,
                text=TEXT,
                robot=robot,
                out_dir=out,
                llm="bench-vlm",
                base_url=server.base_url,
                retarget=raised,
            )
            seconds = time.perf_counter() - start
    trips = server.round_trips() if hasattr(server, "round_trips") else None
    return {
        "requests": len(server.requests),
        "round_trips": trips,
        "seconds": seconds,
        "in_latencies": seconds / latency,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--latency", type=float, default=2.0, help="seconds before each answer")
    parser.add_argument("--repeats", type=int, default=1)
    args = parser.parse_args()
    from tests.edit_humans import arm_raise_human

    from harmon.retarget import retarget
    from harmon.robots import load_robot

    robot = load_robot("gr1t1")
    raised = retarget(arm_raise_human(robot, "r", peak_deg=70.0), robot)
    print(f"latency {args.latency:g} s per answer; load average {os.getloadavg()[0]:.1f}")
    print("| case | requests | round trips (chain) | editing [s] | editing / latency |")
    print("|---|---|---|---|---|")
    for name, judges in (("one round", [False, True]), ("two rounds", [False])):
        runs = [run_case(judges, args.latency, robot, raised) for _ in range(args.repeats)]
        best = min(runs, key=lambda r: r["seconds"])
        print(
            f"| {name} | {best['requests']} | {best['round_trips']} | {best['seconds']:.1f} | {best['in_latencies']:.1f} |"
        )


if __name__ == "__main__":
    main()
