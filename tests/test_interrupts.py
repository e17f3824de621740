"""A Ctrl-C is recognised whatever exception compiled code turned it into."""

from __future__ import annotations

import os
import signal

import pytest

from harmon.interrupts import interrupted, watching


def test_a_ctrl_c_inside_an_import_is_still_a_ctrl_c():
    with pytest.raises(ImportError) as caught:
        try:
            raise KeyboardInterrupt()
        except KeyboardInterrupt as exc:
            raise ImportError("initialization failed") from exc
    assert interrupted(caught.value) and interrupted(KeyboardInterrupt())
    assert not interrupted(ValueError("Buffer dtype mismatch"))


def test_while_watching_any_error_after_a_sigint_counts_as_the_interrupt():
    with watching():
        with pytest.raises(KeyboardInterrupt):
            os.kill(os.getpid(), signal.SIGINT)
            for _ in range(1000):  # the handler runs between bytecodes
                pass
        assert interrupted(ValueError("Buffer dtype mismatch"))  # what a solver said when it was hit
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    with watching():
        assert not interrupted(ValueError("a real error"))  # a new run starts uninterrupted
