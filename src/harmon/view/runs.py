"""What the viewer shows of one output folder: the motions, the plan's timeline, the editing rounds.

A folder needs ``motion.npz``; ``human_motion.npy``, ``plan.json``, ``report.json`` and
``agents/`` (``judge_roundK.json``, ``adjust_roundK.json``) are shown when they are there.
"""

from __future__ import annotations

import json
import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from harmon.errors import InputError
from harmon.io.motion_file import FILE_NAME
from harmon.io.plan_file import plan_entries
from harmon.render.human import load_human_joints
from harmon.robots.model import RobotModel
from harmon.robots.saved import open_motion
from harmon.types import HumanMotion, RobotMotion

log = logging.getLogger(__name__)

HUMAN_FILE = "human_motion.npy"
PLAN_FILE = "plan.json"
REPORT_FILE = "report.json"
AGENTS_DIR = "agents"
MAX_JSON_BYTES = 8 * 1024 * 1024  # larger side files are not read


@dataclass(frozen=True)
class TimelineEntry:
    """One timed entry of the motion plan."""

    label: str  # e.g. "wave (right)"
    lane: str  # body | head | hands
    start: float  # [s]
    end: float  # [s]


@dataclass(frozen=True)
class EditRound:
    """One judge call of the editing loop and the adjustment that followed it."""

    index: int
    success: bool | None
    robot_motion: str
    suggestion: str
    commands: tuple[tuple[int, str, str], ...]  # (sampled frame, left wrist, right wrist)


@dataclass(frozen=True)
class Run:
    """One output folder, loaded."""

    folder: Path
    name: str  # shown above the robot
    motion: RobotMotion
    robot: RobotModel  # the robot the motion was made for (the spec its motion.npz records)
    human: HumanMotion | None
    timeline: tuple[TimelineEntry, ...]
    rounds: tuple[EditRound, ...]
    mode: str  # editing mode from report.json, "" when unknown
    classify: str  # why wrist editing was or was not tried, "" when unknown

    @property
    def text(self) -> str:
        return self.motion.text


def _read_json(path: Path) -> Any:
    """Parsed JSON of a side file, or None (with a warning) when it is missing, too big or broken."""
    if not path.is_file():
        return None
    try:
        if path.stat().st_size > MAX_JSON_BYTES:
            log.warning("%s: larger than %d bytes, not shown", path, MAX_JSON_BYTES)
            return None
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        log.warning("%s: cannot read (%s), not shown", path, exc)
        return None


def timeline_from_plan(plan: Any) -> tuple[TimelineEntry, ...]:
    """Timed entries of a ``plan.json`` (the composer's ``harmon.motion_plan/1``), in start order."""
    return tuple(TimelineEntry(e.label, e.lane, e.start, e.end) for e in plan_entries(plan))


def _commands(adjust: Any) -> tuple[tuple[int, str, str], ...]:
    out: list[tuple[int, str, str]] = []
    for entry in adjust if isinstance(adjust, list) else []:
        if not isinstance(entry, dict) or not isinstance(entry.get("movement"), dict):
            continue
        move = entry["movement"]
        try:
            frame = int(entry.get("frame", len(out)))
        except (TypeError, ValueError):
            continue
        out.append((frame, str(move.get("left_wrist", "")), str(move.get("right_wrist", ""))))
    return tuple(out)


def rounds_from_agents(agents: Path, report: Any) -> tuple[EditRound, ...]:
    """Editing rounds from ``agents/judge_roundK.json`` and ``adjust_roundK+1.json`` (the recorded
    exchanges), else from ``report.json``'s ``edit.rounds``."""
    out = []
    k = 0
    while (agents / f"judge_round{k}.json").is_file():
        judge = _read_json(agents / f"judge_round{k}.json") or {}
        verdict = judge.get("result") if isinstance(judge, dict) else None
        adjust = _read_json(agents / f"adjust_round{k + 1}.json") or {}
        verdict = verdict if isinstance(verdict, dict) else {}
        commands = _commands(adjust.get("result") if isinstance(adjust, dict) else None)
        out.append(_round(k, verdict, commands))
        k += 1
    if out:
        return tuple(out)
    edit = report.get("edit") if isinstance(report, dict) else None
    records = edit.get("rounds") if isinstance(edit, dict) else None
    for k, record in enumerate(records if isinstance(records, list) else []):
        if isinstance(record, dict):
            judge = record.get("judge")
            out.append(_round(k, judge if isinstance(judge, dict) else {}, _commands(record.get("commands"))))
    return tuple(out)


def _round(k: int, verdict: dict, commands: tuple[tuple[int, str, str], ...]) -> EditRound:
    success = verdict.get("success")
    return EditRound(
        index=k,
        success=success if isinstance(success, bool) else None,
        robot_motion=str(verdict.get("robot_motion", "")),
        suggestion=str(verdict.get("suggestion", "")),
        commands=commands,
    )


def load_run(folder: Path | str, name: str | None = None) -> Run:
    """The output folder ``folder``; an :class:`InputError` when it holds no ``motion.npz``."""
    folder = Path(folder)
    if not folder.is_dir():
        raise InputError(str(folder), "no such folder (expected an output folder holding motion.npz)")
    if not (folder / FILE_NAME).is_file():
        raise InputError(str(folder), f"has no {FILE_NAME} (expected a harmon generate or retarget output folder)")
    saved = open_motion(folder / FILE_NAME)
    motion = saved.motion
    human = None
    if (folder / HUMAN_FILE).is_file():
        try:
            human = load_human_joints(folder / HUMAN_FILE, motion.fps)
        except InputError as exc:
            log.warning("%s; the human skeleton is not shown", exc)
    report = _read_json(folder / REPORT_FILE)
    found = report.get("edit") if isinstance(report, dict) else None
    edit: dict[str, Any] = found if isinstance(found, dict) else {}
    classify = edit["classify"] if isinstance(edit.get("classify"), dict) else {}
    return Run(
        folder=folder,
        name=name or folder.resolve().name,
        motion=motion,
        robot=saved.robot,
        human=human,
        timeline=timeline_from_plan(_read_json(folder / PLAN_FILE)),
        rounds=rounds_from_agents(folder / AGENTS_DIR, report),
        mode=str(edit.get("mode", "")),
        classify=str(classify.get("reasoning", "")),
    )


def load_runs(folders: list[Path]) -> list[Run]:
    """Every folder loaded; names made unique (``a``, ``a (2)``) when two folders share one."""
    runs: list[Run] = []
    seen: dict[str, int] = {}
    for folder in folders:
        base = Path(folder).resolve().name
        seen[base] = seen.get(base, 0) + 1
        runs.append(load_run(folder, base if seen[base] == 1 else f"{base} ({seen[base]})"))
    return runs
