"""Errors say what is wrong and list what would be valid."""

from __future__ import annotations

from harmon.errors import InputError, UnknownNameError


def test_errors_say_what_is_wrong_and_what_is_valid():
    assert str(InputError("--rate", "must be positive")) == "--rate: must be positive"
    error = UnknownNameError("robot", "gr9", ["gr1t2", "gr1t1"])
    assert str(error) == "unknown robot 'gr9'; valid: gr1t1, gr1t2" and error.valid == ["gr1t1", "gr1t2"]
