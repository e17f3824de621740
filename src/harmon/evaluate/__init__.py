"""Evaluation: signals and predicates over robot motions, the output contract, ``harmon eval``.

``harmon.evaluate.runner`` (``run_eval``, ``evaluate_motion``) drives the pipeline and is
imported on its own.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from harmon.lazy import lazy_exports

if TYPE_CHECKING:
    from harmon.evaluate.contract import ContractResult, Violation, check_contract
    from harmon.evaluate.parse import PredicateError, parse_predicate, parse_predicates
    from harmon.evaluate.predicates import PredicateResult
    from harmon.evaluate.prompts import EvalPrompt, load_prompts
    from harmon.evaluate.signals import ArraySignals, Signals, UnknownSignalError, signal_names
    from harmon.kinematics import MotionKinematics

_EXPORTS = {
    "ContractResult": "harmon.evaluate.contract",
    "Violation": "harmon.evaluate.contract",
    "check_contract": "harmon.evaluate.contract",
    "MotionKinematics": "harmon.kinematics",
    "PredicateError": "harmon.evaluate.parse",
    "parse_predicate": "harmon.evaluate.parse",
    "parse_predicates": "harmon.evaluate.parse",
    "PredicateResult": "harmon.evaluate.predicates",
    "EvalPrompt": "harmon.evaluate.prompts",
    "load_prompts": "harmon.evaluate.prompts",
    "ArraySignals": "harmon.evaluate.signals",
    "Signals": "harmon.evaluate.signals",
    "UnknownSignalError": "harmon.evaluate.signals",
    "signal_names": "harmon.evaluate.signals",
}
__getattr__ = lazy_exports(__name__, _EXPORTS)

__all__ = [
    "ArraySignals",
    "ContractResult",
    "EvalPrompt",
    "MotionKinematics",
    "PredicateError",
    "PredicateResult",
    "Signals",
    "UnknownSignalError",
    "Violation",
    "check_contract",
    "load_prompts",
    "parse_predicate",
    "parse_predicates",
    "signal_names",
]
