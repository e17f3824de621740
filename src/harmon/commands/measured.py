"""Measured values shown beside their limits, with the digits it takes to see which side they fall on."""

from __future__ import annotations

import math

DIGITS = 3  # significant digits shown at least
MAX_DIGITS = 17  # enough for any float


def _side(a: float, b: float) -> int:
    return (a > b) - (a < b)


def beside(value: float, limit: float) -> str:
    """``value`` with at least :data:`DIGITS` significant digits, and more until it no longer reads as
    ``limit`` or as lying on the other side of it (4.0004 against 4 is "4.0004", not "4")."""
    if not (math.isfinite(value) and math.isfinite(limit)):
        return f"{value:.{DIGITS}g}"
    for digits in range(DIGITS, MAX_DIGITS + 1):
        text = f"{value:.{digits}g}"
        if _side(float(text), limit) == _side(value, limit):
            return text
    return repr(value)


def against(value: float | None, op: str, limit: float, unit: str = "") -> str:
    """ "0.186 (limit <= 0.05)": a measured value and its limit, units after both when given."""
    unit = f" {unit}" if unit else ""
    shown = "n/a" if value is None else f"{beside(value, limit)}{unit}"
    return f"{shown} (limit {op} {limit:g}{unit})"


__all__ = ["against", "beside"]
