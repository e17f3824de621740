"""Evaluation: signals and predicates over robot motions, the output contract, ``harmon eval``."""
