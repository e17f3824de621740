"""The robot interface the execution stage streams to: connect, stream, command, stop.

An adapter is a context manager::

    with make_adapter("dry-run", plan, robot_model, log_dir=out) as robot:
        robot.send_upper_body(t, positions)       # joint targets [rad], in ``robot.joint_names`` order
        robot.send_locomotion(t, vx, vy, yaw_rate)
    # leaving the block calls stop() then disconnect(), also on errors

``t`` is the plan's execution time [s] of the command; adapters that talk to hardware pace the
stream on the wall clock (see :mod:`harmon.execute.adapters.player`).
"""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np

from harmon.errors import HarmonError


class AdapterError(HarmonError):
    """The robot backend refused or failed a request."""


class DeviceNotConnectedError(AdapterError):
    """A command was sent before ``connect()`` (or after ``disconnect()``)."""

    def __init__(self, backend: str) -> None:
        self.backend = backend
        super().__init__(f"{backend} robot is not connected; call connect() or use it as a context manager")


class UnsupportedCommandError(AdapterError):
    """The backend cannot carry out this kind of command."""

    def __init__(self, backend: str, command: str, remedy: str) -> None:
        self.backend, self.command, self.remedy = backend, command, remedy
        super().__init__(f"{backend} cannot send {command}: {remedy}")


class RobotAdapter(ABC):
    """One robot backend."""

    name: str = "robot"
    supports_locomotion: bool = True
    realtime: bool = True  # paced on the wall clock unless asked otherwise (hardware)
    log_file: str | None = None  # the file this backend writes into its log folder, if any

    def __init__(self, joint_names: tuple[str, ...], rate: float) -> None:
        self.joint_names = tuple(joint_names)  # order of the positions passed to send_upper_body
        self.rate = float(rate)  # [Hz] control rate of the stream
        self._connected = False

    @property
    def is_connected(self) -> bool:
        return self._connected

    def _require_connected(self) -> None:
        if not self._connected:
            raise DeviceNotConnectedError(self.name)

    def check_plan(self, plan) -> None:  # noqa: B027 - optional hook, accepts every plan by default
        """Refuse, before connecting, a plan this backend cannot carry out (raise an AdapterError)."""

    @abstractmethod
    def connect(self) -> None: ...

    @abstractmethod
    def send_upper_body(self, t: float, positions: np.ndarray) -> None:
        """Joint position targets (J,) [rad] at execution time ``t`` [s]."""

    @abstractmethod
    def send_locomotion(self, t: float, vx: float, vy: float, yaw_rate: float) -> None:
        """Walking command in the body frame: [m/s], [m/s], [rad/s]."""

    @abstractmethod
    def stop(self) -> None:
        """Zero walking velocity and hold the current joint targets."""

    @abstractmethod
    def disconnect(self) -> None: ...

    def summary(self) -> dict:
        return {"backend": self.name}

    def __enter__(self) -> RobotAdapter:
        self.connect()
        return self

    def __exit__(self, *exc) -> None:
        try:
            if self._connected:
                self.stop()
        finally:
            self.disconnect()
