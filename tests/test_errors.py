"""Errors carry their data; a Ctrl-C is recognised even when an extension turned it into another error."""

from __future__ import annotations

from harmon.errors import InputError, UnknownNameError, caused_by_interrupt


def test_errors_say_what_is_wrong_and_what_is_valid():
    assert str(InputError("--rate", "must be positive")) == "--rate: must be positive"
    error = UnknownNameError("robot", "gr9", ["gr1t2", "gr1t1"])
    assert str(error) == "unknown robot 'gr9'; valid: gr1t1, gr1t2" and error.valid == ["gr1t1", "gr1t2"]


def test_a_ctrl_c_inside_an_import_is_still_a_ctrl_c():
    try:
        try:
            raise KeyboardInterrupt()
        except KeyboardInterrupt as exc:
            raise ImportError("initialization failed") from exc
    except ImportError as wrapped:
        assert caused_by_interrupt(wrapped)
    assert not caused_by_interrupt(ValueError("x")) and caused_by_interrupt(KeyboardInterrupt())
