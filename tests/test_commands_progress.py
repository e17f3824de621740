"""Long stages say so: one note per stage projected past a minute, whatever stderr is."""

from __future__ import annotations

from harmon.commands.progress import Pace, stage_progress


class Clock:
    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


def test_a_stage_projected_past_a_minute_is_announced_once(capsys):
    clock = Clock()
    pace = Pace(clock)
    pace.update("render", 0, 1800)
    for done in (10, 20, 40, 60):
        clock.now = done / 10  # 10 frames per second: 1800 frames take 3 minutes
        pace.update("render", done, 1800)
    clock.now = 1.0
    pace.update("retarget", 1, 1000)
    clock.now = 4.0
    pace.update("retarget", 999, 1000)  # fast: no note
    assert capsys.readouterr().err.splitlines() == [
        "harmon: note: render: 40 of 1800 done after 4 s; about 3 min in all"
    ]


def test_without_a_terminal_the_callback_still_measures(capsys):
    with stage_progress() as progress:
        assert progress is not None  # pytest's stderr is no terminal: no bars, but the pace is watched
        progress("retarget", 1, 10)
    with stage_progress(enabled=False) as progress:
        assert progress is None
    assert capsys.readouterr().err == ""
