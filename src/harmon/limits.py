"""Limits a user can see: the longest motion any generator makes, shared by the commands and the composer.

A description or a ``--duration`` asking for more is capped to these values (with a note saying so),
so that no input makes a run unbounded.
"""

from __future__ import annotations

MAX_DURATION_S = 60.0  # [s] longest motion from text or --duration
MIN_DURATION_S = 0.5  # [s] shortest --duration
