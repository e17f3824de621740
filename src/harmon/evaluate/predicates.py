"""The predicate language of ``shared/eval/README.md``, evaluated on a ``SignalSource``
(``Signals`` of a robot motion, or ``ArraySignals``).

Each predicate is a frozen dataclass whose ``evaluate`` returns a ``PredicateResult``: whether
it held and the measured value that decided it (longest run, episodes, reversals, a delta, ...).
``parse_predicate`` turns the JSON form into these types (see ``harmon.evaluate.parse``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from harmon.evaluate import series
from harmon.evaluate.signals import SignalSource, signal_unit

EPISODE_GAP = 0.1  # [s] runs of a condition closer than this are one episode
EPS = 1e-9  # slack on comparisons of measured values with thresholds


@dataclass(frozen=True)
class PredicateResult:
    """Outcome of one predicate on one motion."""

    type: str
    description: str  # the predicate in words, e.g. "holds pos.right_hand.z > pos.head.z for 0.5 s"
    passed: bool
    measured: float | None  # the value that decided it, in ``unit``
    label: str = ""  # what ``measured`` is: "longest", "episodes", "reversals", "change", ...
    unit: str = ""  # "s", "m", "deg" or ""
    children: tuple[PredicateResult, ...] = ()
    missing: str = ""  # why it is not applicable on the robot (a part it does not have); "" when it is

    @property
    def applicable(self) -> bool:
        return not self.missing

    def summary(self) -> str:
        """One line for a failure table: the predicate and what was measured."""
        if self.missing:
            return f"{self.description}: not applicable ({self.missing})"
        if self.type in ("all", "any"):
            return f"{self.type} of [" + "; ".join(c.summary() for c in self.children) + "]"
        if self.type == "not":
            return f"not ({self.children[0].summary()})"
        value = "n/a" if self.measured is None else f"{self.measured:.3g}"
        return f"{self.description}: {self.label} {value}{(' ' + self.unit) if self.unit else ''}"

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "type": self.type,
            "description": self.description,
            "passed": self.passed,
            "measured": self.measured,
            "label": self.label,
            "unit": self.unit,
        }
        if self.children:
            out["children"] = [c.to_dict() for c in self.children]
        if self.missing:
            out["not_applicable"] = self.missing
        return out


class Predicate(Protocol):
    @property
    def type(self) -> str: ...

    def evaluate(self, signals: SignalSource) -> PredicateResult: ...

    def describe(self) -> str: ...


@dataclass(frozen=True)
class Condition:
    """True at a frame when ``lhs op rhs + offset``."""

    lhs: str
    op: str  # ">" or "<"
    rhs: str | float
    offset: float = 0.0

    def mask(self, signals: SignalSource) -> np.ndarray:
        """(T,) bool."""
        left = signals[self.lhs]
        right = (signals[self.rhs] if isinstance(self.rhs, str) else float(self.rhs)) + self.offset
        return left > right if self.op == ">" else left < right

    def describe(self) -> str:
        rhs = self.rhs if isinstance(self.rhs, str) else f"{self.rhs:g}"
        if self.offset:
            rhs = f"{rhs} {'+' if self.offset > 0 else '-'} {abs(self.offset):g}"
        return f"{self.lhs} {self.op} {rhs}"


def _result(
    pred: Predicate,
    passed: bool,
    measured: float | None,
    label: str,
    unit: str = "",
    children: tuple[PredicateResult, ...] = (),
) -> PredicateResult:
    value = None if measured is None else float(measured)
    return PredicateResult(
        type=pred.type,
        description=pred.describe(),
        passed=bool(passed),
        measured=value,
        label=label,
        unit=unit,
        children=children,
    )


@dataclass(frozen=True)
class Holds:
    condition: Condition
    seconds: float  # [s] minimum contiguous duration
    type: str = field(default="holds", init=False)

    def describe(self) -> str:
        return f"holds {self.condition.describe()} for {self.seconds:g} s"

    def evaluate(self, signals: SignalSource) -> PredicateResult:
        longest = series.longest_run(self.condition.mask(signals), signals.fps)
        return _result(self, longest >= self.seconds - EPS, round(longest, 4), "longest", "s")


@dataclass(frozen=True)
class Episodes:
    condition: Condition
    min_count: int
    type: str = field(default="episodes", init=False)

    def describe(self) -> str:
        return f"episodes of {self.condition.describe()} >= {self.min_count}"

    def evaluate(self, signals: SignalSource) -> PredicateResult:
        spans = series.merge_runs(series.runs(self.condition.mask(signals)), signals.fps, EPISODE_GAP)
        return _result(self, len(spans) >= self.min_count, len(spans), "episodes")


@dataclass(frozen=True)
class Oscillates:
    signal: str
    min_reversals: int
    min_amplitude: float
    when: Condition | None = None
    type: str = field(default="oscillates", init=False)

    def describe(self) -> str:
        text = f"oscillates {self.signal} >= {self.min_reversals} reversals of >= {self.min_amplitude:g}"
        return text + (f" while {self.when.describe()}" if self.when else "")

    def evaluate(self, signals: SignalSource) -> PredicateResult:
        values = signals[self.signal]
        if self.when is None:
            spans = [(0, len(values))]
        else:
            spans = series.runs(self.when.mask(signals))
        best = max((series.count_reversals(values[a:b], self.min_amplitude) for a, b in spans), default=0)
        return _result(self, best >= self.min_reversals, best, "reversals")


@dataclass(frozen=True)
class DeltaFinal:
    signal: str
    min: float | None = None
    max: float | None = None
    type: str = field(default="delta_final", init=False)

    def describe(self) -> str:
        bounds = [
            f">= {self.min:g}" if self.min is not None else "",
            f"<= {self.max:g}" if self.max is not None else "",
        ]
        return f"final change of {self.signal} " + " and ".join(b for b in bounds if b)

    def evaluate(self, signals: SignalSource) -> PredicateResult:
        values = signals[self.signal]
        delta = values[-1] - values[0]
        ok = (self.min is None or delta >= self.min - EPS) and (self.max is None or delta <= self.max + EPS)
        return _result(self, ok, delta, "change", signal_unit(self.signal))


@dataclass(frozen=True)
class DeltaMin:
    signal: str
    max: float
    type: str = field(default="delta_min", init=False)

    def describe(self) -> str:
        return f"lowest {self.signal} minus first <= {self.max:g}"

    def evaluate(self, signals: SignalSource) -> PredicateResult:
        values = signals[self.signal]
        delta = values.min() - values[0]
        return _result(self, delta <= self.max + EPS, delta, "lowest change", signal_unit(self.signal))


@dataclass(frozen=True)
class DeltaMax:
    signal: str
    min: float
    type: str = field(default="delta_max", init=False)

    def describe(self) -> str:
        return f"highest {self.signal} minus first >= {self.min:g}"

    def evaluate(self, signals: SignalSource) -> PredicateResult:
        values = signals[self.signal]
        delta = values.max() - values[0]
        return _result(self, delta >= self.min - EPS, delta, "highest change", signal_unit(self.signal))


@dataclass(frozen=True)
class Max:
    signal: str
    min: float
    type: str = field(default="max", init=False)

    def describe(self) -> str:
        return f"highest {self.signal} >= {self.min:g}"

    def evaluate(self, signals: SignalSource) -> PredicateResult:
        top = signals[self.signal].max()
        return _result(self, top >= self.min - EPS, top, "highest", signal_unit(self.signal))


@dataclass(frozen=True)
class Min:
    signal: str
    max: float
    type: str = field(default="min", init=False)

    def describe(self) -> str:
        return f"lowest {self.signal} <= {self.max:g}"

    def evaluate(self, signals: SignalSource) -> PredicateResult:
        low = signals[self.signal].min()
        return _result(self, low <= self.max + EPS, low, "lowest", signal_unit(self.signal))


@dataclass(frozen=True)
class Not:
    pred: Predicate
    type: str = field(default="not", init=False)

    def describe(self) -> str:
        return f"not ({self.pred.describe()})"

    def evaluate(self, signals: SignalSource) -> PredicateResult:
        inner = self.pred.evaluate(signals)
        return _result(self, not inner.passed, inner.measured, inner.label, inner.unit, (inner,))


@dataclass(frozen=True)
class All:
    preds: tuple[Predicate, ...]
    type: str = field(default="all", init=False)

    def describe(self) -> str:
        return "all of [" + "; ".join(p.describe() for p in self.preds) + "]"

    def evaluate(self, signals: SignalSource) -> PredicateResult:
        inner = tuple(p.evaluate(signals) for p in self.preds)
        held = sum(r.passed for r in inner)
        return _result(self, held == len(inner), held, "held", f"of {len(inner)}", inner)


@dataclass(frozen=True)
class Any_:
    preds: tuple[Predicate, ...]
    type: str = field(default="any", init=False)

    def describe(self) -> str:
        return "any of [" + "; ".join(p.describe() for p in self.preds) + "]"

    def evaluate(self, signals: SignalSource) -> PredicateResult:
        inner = tuple(p.evaluate(signals) for p in self.preds)
        held = sum(r.passed for r in inner)
        return _result(self, held >= 1, held, "held", f"of {len(inner)}", inner)


def signals_read(pred: Predicate | Condition) -> list[str]:
    """The signal names a predicate reads (its conditions' sides, its signal, its children's)."""
    out: list[str] = []
    for name in ("lhs", "rhs", "signal"):
        value = getattr(pred, name, None)
        if isinstance(value, str):
            out.append(value)
    for name in ("condition", "when", "pred"):
        inner = getattr(pred, name, None)
        if inner is not None:
            out += signals_read(inner)
    for inner in getattr(pred, "preds", ()):
        out += signals_read(inner)
    return out


def evaluate_on_robot(pred: Predicate, signals: SignalSource) -> PredicateResult:
    """``pred`` on ``signals``; not applicable when it reads a signal that tells nothing on the robot
    (``Signals.missing``): no motion of that robot could meet it or fail it."""
    missing = getattr(signals, "missing", None)
    if missing is not None:
        reasons = [r for r in dict.fromkeys(missing(name) for name in signals_read(pred)) if r]
        if reasons:
            return PredicateResult(
                pred.type, pred.describe(), False, None, "not applicable", missing="; ".join(reasons)
            )
    return pred.evaluate(signals)
