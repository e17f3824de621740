"""One threshold table: the quality checks and the output contract fail a motion at the same numbers,
the retargeter keeps the flights the table allows, and a new row is checked without more code."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from harmon.errors import UnknownNameError
from harmon.evaluate.contract import check_contract
from harmon.quality import assess
from harmon.quality.checks import run_checks
from harmon.retarget import IkConfig, grounding
from harmon.thresholds import THRESHOLDS, Threshold, threshold
from tests.quality_motions import shifted, standing


def _verdicts(motion, robot, metric: str) -> tuple[bool | None, set[str]]:
    """The quality check of ``metric`` and the contract's failed rules for ``motion``."""
    quality = assess(motion, robot=robot, collisions=False)
    [check] = [c for c in quality.checks if c.threshold.metric == metric]
    return check.passed, set(check_contract(motion, robot).checks_failed())


@pytest.mark.parametrize("depth_cm, fails", [(1.5, False), (2.5, True)])
def test_quality_and_contract_agree_on_a_sole_below_the_floor(robot, depth_cm, fails):
    sunk = shifted(standing()[0].motion, offset=(0.0, 0.0, -depth_cm / 100))
    passed, contract = _verdicts(sunk, robot, "feet.penetration_max_cm")
    assert passed is not fails and ("sole_below_floor" in contract) is fails
    assert threshold("feet.penetration_max_cm").value == 2.0


@pytest.mark.parametrize("seconds, fails", [(0.4, False), (0.7, True)])
def test_quality_and_contract_agree_on_a_flight(robot, seconds, fails):
    motion = standing()[0].motion
    frames = int(round(seconds * motion.fps))
    root = motion.root_pos.copy()
    root[20 : 20 + frames, 2] += 0.10  # both soles 10 cm up
    passed, contract = _verdicts(replace(motion, root_pos=root), robot, "feet.flight_max_s")
    assert passed is not fails and ("floating" in contract) is fails


def test_a_hovering_motion_fails_the_grounded_share_in_both(robot):
    hover = shifted(standing()[0].motion, offset=(0.0, 0.0, 0.10))
    passed, contract = _verdicts(hover, robot, "feet.grounded_share")
    assert passed is False and "floating" in contract


def test_the_retargeter_keeps_flights_as_long_as_the_table_allows():
    config = IkConfig()
    assert threshold("feet.flight_max_s").value == config.max_flight
    fps = 30.0
    jump = np.zeros(60)
    jump[10 : 10 + int(0.45 * fps)] = 0.2  # 0.45 s up: a jump, kept
    assert not grounding.floating_correction(jump, fps, config).any()


def test_a_new_row_is_checked_by_the_table_alone(monkeypatch):
    row = Threshold("dynamics.zmp_outside_share", "<=", 0.1, "", "frames with the ZMP outside the support")
    monkeypatch.setattr("harmon.quality.checks.THRESHOLDS", (*THRESHOLDS, row))
    checks = {c.threshold.metric: c for c in run_checks({"dynamics": {"zmp_outside_share": 0.3}})}
    assert checks["dynamics.zmp_outside_share"].passed is False and checks["feet.sliding_share"].passed is None
    with pytest.raises(UnknownNameError, match="unknown threshold 'feet.nothing'"):
        threshold("feet.nothing")
