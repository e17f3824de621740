"""JSON predicates (``shared/eval/README.md``) to typed predicates, with errors that name the field."""

from __future__ import annotations

from typing import Any

from harmon.errors import InputError, UnknownNameError
from harmon.evaluate import predicates as P
from harmon.evaluate.signals import check_signal_name


class PredicateError(InputError):
    """A predicate is malformed; ``source`` names the prompt, ``field`` the offending key."""

    def __init__(self, prompt: str, field: str, problem: str) -> None:
        self.prompt = prompt
        self.field = field
        super().__init__(f"prompt {prompt}", f"{field}: {problem}")


# type -> (required keys, optional keys), besides "type"
SCHEMA: dict[str, tuple[frozenset[str], frozenset[str]]] = {
    "holds": (frozenset({"lhs", "op", "rhs", "for"}), frozenset({"offset"})),
    "episodes": (frozenset({"lhs", "op", "rhs", "min"}), frozenset({"offset"})),
    "oscillates": (frozenset({"signal", "min_reversals", "min_amplitude"}), frozenset({"when"})),
    "delta_final": (frozenset({"signal"}), frozenset({"min", "max"})),
    "delta_min": (frozenset({"signal", "max"}), frozenset()),
    "delta_max": (frozenset({"signal", "min"}), frozenset()),
    "max": (frozenset({"signal", "min"}), frozenset()),
    "min": (frozenset({"signal", "max"}), frozenset()),
    "not": (frozenset({"pred"}), frozenset()),
    "all": (frozenset({"preds"}), frozenset()),
    "any": (frozenset({"preds"}), frozenset()),
}
CONDITION_KEYS = (frozenset({"lhs", "op", "rhs"}), frozenset({"offset"}))


class _Parser:
    def __init__(self, prompt: str, keypoints: tuple[str, ...]) -> None:
        self.prompt = prompt
        self.keypoints = keypoints

    def fail(self, field: str, problem: str) -> PredicateError:
        return PredicateError(self.prompt, field, problem)

    def keys(self, raw: Any, where: str, required: frozenset[str], optional: frozenset[str]) -> None:
        if not isinstance(raw, dict):
            raise self.fail(where, f"must be a JSON object, got {type(raw).__name__}")
        missing = sorted(required - raw.keys())
        if missing:
            raise self.fail(where, f"missing key {missing[0]!r}")
        extra = sorted(raw.keys() - required - optional - {"type"})
        if extra:
            raise self.fail(f"{where}.{extra[0]}", f"unknown key; valid: {', '.join(sorted(required | optional))}")

    def number(self, raw: dict, key: str, where: str, *, positive: bool = False) -> float:
        value = raw[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(f"{where}.{key}", f"must be a number, got {value!r}")
        if positive and value < 0:
            raise self.fail(f"{where}.{key}", f"must be >= 0, got {value!r}")
        return float(value)

    def count(self, raw: dict, key: str, where: str) -> int:
        value = raw[key]
        if isinstance(value, bool) or not isinstance(value, int) or value < 0:
            raise self.fail(f"{where}.{key}", f"must be a non-negative integer, got {value!r}")
        return value

    def signal(self, raw: dict, key: str, where: str) -> str:
        name = raw[key]
        if not isinstance(name, str):
            raise self.fail(f"{where}.{key}", f"must be a signal name, got {name!r}")
        try:
            check_signal_name(name, self.keypoints)
        except UnknownNameError as exc:
            raise self.fail(f"{where}.{key}", str(exc)) from None
        return name

    def condition(self, raw: Any, where: str, *, inline: bool = False) -> P.Condition:
        """``inline``: the condition's keys sit in a predicate whose keys were already checked."""
        if not inline:
            self.keys(raw, where, *CONDITION_KEYS)
        if raw["op"] not in (">", "<"):
            raise self.fail(f"{where}.op", f"must be '>' or '<', got {raw['op']!r}")
        rhs: str | float
        if isinstance(raw["rhs"], str):
            rhs = self.signal(raw, "rhs", where)
        else:
            rhs = self.number(raw, "rhs", where)
        offset = self.number(raw, "offset", where) if "offset" in raw else 0.0
        return P.Condition(lhs=self.signal(raw, "lhs", where), op=raw["op"], rhs=rhs, offset=offset)

    def predicate(self, raw: Any, where: str) -> P.Predicate:
        if not isinstance(raw, dict):
            raise self.fail(where, f"must be a JSON object, got {type(raw).__name__}")
        kind = raw.get("type")
        if kind not in SCHEMA:
            raise self.fail(f"{where}.type", f"unknown predicate type {kind!r}; valid: {', '.join(SCHEMA)}")
        self.keys(raw, where, *SCHEMA[kind])
        if kind == "holds":
            return P.Holds(self.condition(raw, where, inline=True), self.number(raw, "for", where, positive=True))
        if kind == "episodes":
            return P.Episodes(self.condition(raw, where, inline=True), self.count(raw, "min", where))
        if kind == "oscillates":
            when = self.condition(raw["when"], f"{where}.when") if "when" in raw else None
            return P.Oscillates(
                self.signal(raw, "signal", where),
                self.count(raw, "min_reversals", where),
                self.number(raw, "min_amplitude", where, positive=True),
                when,
            )
        if kind == "delta_final":
            lo = self.number(raw, "min", where) if "min" in raw else None
            hi = self.number(raw, "max", where) if "max" in raw else None
            if lo is None and hi is None:
                raise self.fail(where, "delta_final needs 'min', 'max' or both")
            return P.DeltaFinal(self.signal(raw, "signal", where), lo, hi)
        if kind in ("delta_min", "min"):
            low: type[P.DeltaMin] | type[P.Min] = P.DeltaMin if kind == "delta_min" else P.Min
            return low(self.signal(raw, "signal", where), self.number(raw, "max", where))
        if kind in ("delta_max", "max"):
            high: type[P.DeltaMax] | type[P.Max] = P.DeltaMax if kind == "delta_max" else P.Max
            return high(self.signal(raw, "signal", where), self.number(raw, "min", where))
        if kind == "not":
            return P.Not(self.predicate(raw["pred"], f"{where}.pred"))
        items = raw["preds"]
        if not isinstance(items, list) or not items:
            raise self.fail(f"{where}.preds", "must be a non-empty list of predicates")
        inner = tuple(self.predicate(p, f"{where}.preds[{i}]") for i, p in enumerate(items))
        return P.All(inner) if kind == "all" else P.Any_(inner)


def parse_predicate(raw: Any, prompt: str, keypoints: tuple[str, ...], where: str = "pred") -> P.Predicate:
    """A typed predicate from its JSON form; ``PredicateError`` names ``prompt`` and the field."""
    return _Parser(prompt, keypoints).predicate(raw, where)


def parse_predicates(raw: Any, prompt: str, keypoints: tuple[str, ...]) -> tuple[P.Predicate, ...]:
    """The ``preds`` list of a prompt."""
    if not isinstance(raw, list):
        raise PredicateError(prompt, "preds", f"must be a list of predicates, got {type(raw).__name__}")
    parser = _Parser(prompt, keypoints)
    return tuple(parser.predicate(p, f"preds[{i}]") for i, p in enumerate(raw))
