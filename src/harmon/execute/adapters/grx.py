"""``grx`` backend: Fourier's GRx client (``fourier-grx-client``, Zenoh) driving a GR1's upper body.

Install with the ``grx`` extra (``pip install 'harmon[grx]'``; it pulls the Zenoh release the client
pins). The client talks to the ``fourier-grx`` server running on the robot (TCP port 7447, Zenoh
namespace ``gr`` by default) and streams 32 joint position targets in degrees, in the order the
robot spec's ``[adapters.grx]`` table gives as URDF joint names (on the GR1: legs (12), waist (3),
head (3), left arm (7), right arm (7); the order and the head's pitch-roll-yaw sequence follow the
client's documentation of ``RobotClient.move_joints``). Only the GR1 specs have that table: for any
other robot the backend refuses with a clear error.

The client runs in a child process (``harmon.execute.adapters.grx_process``): the Zenoh release it
pins can deadlock a whole process when a session closes, and a child that does not answer is killed.

What this adapter does:

- ``connect``: opens the client (the client checks the server answers ``robot/info``), enables the
  motors only when asked (``enable=True``);
- the first upper-body target is approached with an interpolated move over ``approach_s`` seconds;
  after that, each target is sent as it comes (the player paces the stream at the control rate);
- only the waist, head and arms are sent (``ControlGroup.UPPER_EXTENDED``); the legs keep their
  measured positions, the client fills them in. The Fourier hands are separate devices with their
  own SDK and are not driven here;
- walking: client 0.1.5 has no walking-command interface, so a plan with walk segments is refused
  before connecting (:class:`UnsupportedCommandError`); zero commands are accepted;
- ``stop``: aborts any move and holds the measured positions.
"""

from __future__ import annotations

import importlib.util
import logging
from pathlib import Path
from typing import Any

import numpy as np

from harmon.errors import MissingDependencyError
from harmon.execute.adapters.base import AdapterError, RobotAdapter, UnsupportedCommandError
from harmon.execute.adapters.grx_process import GrxProcess
from harmon.robots.model import RobotModel
from harmon.robots.spec import RobotSpec

log = logging.getLogger(__name__)

ZERO = 1e-9  # walking commands below this are "stand"


def streamed_joints(spec: RobotSpec) -> tuple[str, ...]:
    """The joints the upper-body control group streams, in GRx order (only the GR1 has them)."""
    grx = spec.adapters.grx
    if grx is None:
        raise AdapterError(
            f"the grx backend drives only the Fourier GR1 (gr1t1, gr1t2); robot {spec.name!r} has no "
            "[adapters.grx] joint order in its spec; use --robot-backend dry-run"
        )
    return grx.joints[grx.upper_start :]


class GrxAdapter(RobotAdapter):
    name = "grx"
    supports_locomotion = False

    def __init__(
        self,
        rate: float,
        joints: tuple[str, ...],
        *,
        server_ip: str = "localhost",
        namespace: str = "gr",
        enable: bool = False,
        approach_s: float = 2.0,
    ) -> None:
        super().__init__(joints, rate)
        self.server_ip = server_ip
        self.namespace = namespace
        self.enable = enable
        self.approach_s = float(approach_s)
        self._client: GrxProcess | None = None  # the client's process once connected
        self._sent = 0

    def check_plan(self, plan) -> None:
        if any(s.mode == "walk" for s in plan.locomotion.segments):
            raise UnsupportedCommandError(
                self.name,
                "walking commands",
                "fourier-grx-client has no walking interface; run the walk with the robot's own walking "
                "controller from execute/locomotion.json, or use --robot-backend dry-run",
            )

    def connect(self) -> None:
        if importlib.util.find_spec("fourier_grx_client") is None:
            raise MissingDependencyError("the grx robot backend", "pip install 'harmon[grx]' (fourier-grx-client)")
        client = GrxProcess(self.namespace, self.server_ip)
        try:
            states = client.start()
        except AdapterError as exc:
            reason = str(exc).removeprefix("grx: connecting failed: ")
            raise AdapterError(
                f"grx: no robot server at {self.server_ip} (namespace {self.namespace!r}): {reason}"
            ) from None
        self._client = client
        if not states:
            self.disconnect()
            raise AdapterError(f"grx: the server at {self.server_ip} publishes no joint states")
        if self.enable:
            client.call("enable")
        self._connected = True

    def send_upper_body(self, t: float, positions: np.ndarray) -> None:
        self._require_connected()
        assert self._client is not None
        degrees = np.rad2deg(np.asarray(positions, dtype=np.float64))
        duration = self.approach_s if self._sent == 0 else 0.0
        self._client.call("move", degrees, duration, seconds=duration)
        self._sent += 1

    def send_locomotion(self, t: float, vx: float, vy: float, yaw_rate: float) -> None:
        self._require_connected()
        if max(abs(vx), abs(vy), abs(yaw_rate)) > ZERO:
            raise UnsupportedCommandError(self.name, "walking commands", "fourier-grx-client has no walking interface")

    def stop(self) -> None:
        self._require_connected()
        assert self._client is not None
        self._client.call("abort")

    def disconnect(self) -> None:
        """Close the client; its process is killed when its Zenoh session does not close in time."""
        client, self._client, self._connected = self._client, None, False
        if client is not None:
            client.close()

    def summary(self) -> dict:
        return {
            "backend": self.name,
            "server": f"tcp/{self.server_ip}:7447",
            "namespace": self.namespace,
            "targets_sent": self._sent,
            "joints": list(self.joint_names),
            "not_sent": "legs (walking controller), hands (separate SDK)",
        }


def create(plan: Any, robot: RobotModel, log_dir: Path | None = None, **options: Any) -> GrxAdapter:
    """The ``grx`` entry of :data:`harmon.execute.adapters.ADAPTERS` (``server_ip``, ``namespace``, ...); GR1 only."""
    return GrxAdapter(plan.rate, streamed_joints(robot.spec), **options)
