"""HTML fragments of the viewer's side panel: description, timeline, editing rounds. All text escaped.

Descriptions, plan labels and the agents' answers come from files (and from language models): every
piece of it goes through :func:`html.escape` before it is shown.
"""

from __future__ import annotations

from html import escape

from harmon.view.runs import EditRound, Run, TimelineEntry

LANE_RGB = {"body": "#5b6b8c", "head": "#b7791f", "hands": "#6b46c1"}
LANES = ("body", "head", "hands")


def description_html(run: Run) -> str:
    mode = f" <span style='color:#777'>({escape(run.mode)})</span>" if run.mode else ""
    text = escape(run.text) if run.text else "<i>no description</i>"
    return (
        f"<div style='font-size:0.85em;margin:2px 0'><b>{escape(run.name)}</b>{mode} "
        f"<span style='color:#777'>{escape(run.motion.robot)}, {run.motion.num_frames} frames at "
        f"{run.motion.fps:g} fps</span><br><span class='harmon-text'>{text}</span></div>"
    )


def timeline_html(entries: tuple[TimelineEntry, ...], duration: float, t: float) -> str:
    """The plan's actions as labelled bars on one lane per body part, with a cursor at ``t`` [s]."""
    if not entries:
        return "<div style='font-size:0.8em;color:#777'>no plan.json: no action timeline</div>"
    duration = max(duration, 1e-6)
    lanes = [lane for lane in LANES if any(e.lane == lane for e in entries)]
    rows = []
    for lane in lanes:
        bars = []
        for e in (e for e in entries if e.lane == lane):
            left = 100.0 * min(max(e.start / duration, 0.0), 1.0)
            width = max(100.0 * min((e.end - e.start) / duration, 1.0 - left / 100.0), 1.5)
            active = "outline:2px solid #222;" if e.start <= t <= e.end else ""
            bars.append(
                f"<div class='harmon-action' title='{escape(e.label)} {e.start:.2f}-{e.end:.2f} s' "
                f"style='position:absolute;left:{left:.2f}%;width:{width:.2f}%;top:1px;bottom:1px;"
                f"background:{LANE_RGB[lane]};color:white;font-size:10px;overflow:hidden;white-space:nowrap;"
                f"border-radius:3px;padding-left:2px;{active}'>{escape(e.label)}</div>"
            )
        rows.append(
            f"<div style='display:flex;align-items:center;margin:1px 0'>"
            f"<div style='width:40px;font-size:10px;color:#555'>{lane}</div>"
            f"<div style='position:relative;flex:1;height:16px;background:#eef0f3'>{''.join(bars)}</div></div>"
        )
    cursor = 100.0 * min(max(t / duration, 0.0), 1.0)
    return (
        "<div style='position:relative'>"
        + "".join(rows)
        + f"<div class='harmon-cursor' style='position:absolute;top:0;bottom:0;left:calc(40px + (100% - 40px) * "
        f"{cursor / 100:.4f});width:2px;background:#e53e3e'></div></div>"
    )


def _verdict(r: EditRound) -> str:
    if r.success is None:
        return "<span style='color:#777'>no verdict</span>"
    return "<b style='color:#2f855a'>matches</b>" if r.success else "<b style='color:#c53030'>does not match</b>"


def rounds_html(run: Run) -> str:
    """Each editing round: the judge's verdict, what it saw, its suggestion, the wrist commands."""
    if not run.rounds:
        why = f": {escape(run.classify)}" if run.classify else ""
        return f"<div style='font-size:0.8em;color:#555'><b>{escape(run.name)}</b>: no editing rounds{why}</div>"
    parts = [f"<div style='font-size:0.8em'><b>{escape(run.name)}</b>"]
    for r in run.rounds:
        commands = "".join(
            f"<li>frame {frame}: left {escape(left or '-')}, right {escape(right or '-')}</li>"
            for frame, left, right in r.commands
            if (left, right) != ("no_change", "no_change")
        )
        parts.append(
            f"<div style='margin:4px 0;padding:3px;border-left:3px solid #cbd5e0'>round {r.index}: {_verdict(r)}"
            f"<br><span style='color:#555'>{escape(r.robot_motion)}</span>"
            f"<br>suggestion: {escape(r.suggestion or '-')}"
            + (f"<ul style='margin:2px 0 0 14px;padding:0'>{commands}</ul>" if commands else "")
            + "</div>"
        )
    parts.append("</div>")
    return "".join(parts)
