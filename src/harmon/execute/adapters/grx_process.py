"""Fourier's GRx client in a child process, so that a Zenoh session that hangs cannot hang Harmon.

The Zenoh release ``fourier-grx-client`` pins can deadlock when a session closes while it still
delivers messages: the closing thread holds Python's lock that Zenoh's own threads wait for, and
the whole process stops (a thread with a timeout cannot help). So the client lives in a child
process (``spawn``), driven through a pipe: each call is a message, each answer comes back within
a time limit, and a child that does not answer is killed.
"""

from __future__ import annotations

import logging
import multiprocessing as mp
from multiprocessing.connection import Connection
from typing import Any

from harmon.execute.adapters.base import AdapterError

log = logging.getLogger(__name__)

START_S = 20.0  # [s] longest wait for the child to import the client and reach the server
CALL_S = 5.0  # [s] longest wait for an answer, beyond the duration of a move
CLOSE_S = 3.0  # [s] longest wait for the child to close its session and exit


def _serve(conn: Connection, namespace: str, server_ip: str) -> None:  # pragma: no cover - in the child
    """The child: one RobotClient, answering ``(method, args)`` messages until ``close``."""
    try:
        from fourier_grx_client import ControlGroup, RobotClient
        from loguru import logger

        logger.disable("fourier_grx_client")  # it prints its own line; the parent says it once
        client = RobotClient(namespace=namespace, server_ip=server_ip)
    except Exception as exc:  # the client raises its own ConnectionError subclass
        conn.send(("error", str(exc)))
        return
    states = client.joint_positions
    conn.send(("ok", states is not None and getattr(states, "ndim", 0) > 0))
    while True:
        method, args = conn.recv()
        try:
            if method == "close":
                conn.send(("ok", None))
                client.close()
                return
            if method == "move":
                degrees, duration = args
                client.move_joints(ControlGroup.UPPER_EXTENDED, degrees, duration=duration, degrees=True, blocking=True)
            elif method == "enable":
                client.enable()
            elif method == "abort":
                client.abort()
            conn.send(("ok", None))
        except Exception as exc:
            conn.send(("error", f"{type(exc).__name__}: {exc}"))


class GrxProcess:
    """A RobotClient in a child process: ``start``, ``call(method, ...)``, ``close``."""

    def __init__(self, namespace: str, server_ip: str) -> None:
        self.namespace = namespace
        self.server_ip = server_ip
        self._process: Any = None
        self._conn: Connection | None = None

    def start(self) -> bool:
        """Start the child and connect; whether the server publishes joint states."""
        ctx = mp.get_context("spawn")
        ours, theirs = ctx.Pipe()
        self._process = ctx.Process(
            target=_serve, args=(theirs, self.namespace, self.server_ip), name="harmon-grx", daemon=True
        )
        self._process.start()
        theirs.close()
        self._conn = ours
        try:
            return bool(self._answer("connecting", START_S))
        except AdapterError:
            self.kill()
            raise

    def call(self, method: str, *args: Any, seconds: float = 0.0) -> None:
        """Run ``method`` in the child; it must answer within ``seconds`` + ``CALL_S``."""
        if self._conn is None:
            raise AdapterError("grx: the client process is not running")
        self._conn.send((method, args))
        self._answer(method, seconds + CALL_S)

    def _answer(self, what: str, seconds: float) -> Any:
        assert self._conn is not None
        try:
            ready = self._conn.poll(seconds)
            if not ready:
                raise AdapterError(f"grx: {what} did not finish within {seconds:g} s")
            status, value = self._conn.recv()
        except (EOFError, OSError):
            raise AdapterError(f"grx: the client process ended while {what}") from None
        if status != "ok":
            raise AdapterError(f"grx: {what} failed: {value}")
        return value

    def close(self) -> None:
        """Ask the child to close its session; kill it if it has not exited within ``CLOSE_S``."""
        if self._process is None:
            return
        try:
            if self._conn is not None:
                self._conn.send(("close", ()))
                self._conn.poll(CLOSE_S)
        except (EOFError, OSError):
            pass
        self._process.join(CLOSE_S)
        self.kill()

    def kill(self) -> None:
        process, self._process = self._process, None
        if process is not None and process.is_alive():
            log.warning("grx: the client process did not exit within %g s; it was killed", CLOSE_S)
            process.kill()
            process.join(CLOSE_S)
        if self._conn is not None:
            self._conn.close()
            self._conn = None

    @property
    def alive(self) -> bool:
        return self._process is not None and self._process.is_alive()
