"""A fake GRx server (a Zenoh peer on 127.0.0.1:7447) in a child process, for the grx backend tests.

It answers ``robot/info`` and ``control/enable``, publishes joint states and records position
commands. It runs in its own process because closing a Zenoh session of the pinned release can
deadlock the process that holds it; a child that does not stop is killed.
"""

from __future__ import annotations

import json
import multiprocessing as mp
import threading
import time
from multiprocessing.connection import Connection
from typing import Any

PORT = 7447  # the client always connects to this port
LEG_POSE = [0.0, 0.0, -15.0, 30.0, -15.0, 0.0] * 2  # [deg] what the fake robot's legs report


def _serve(conn: Connection, namespace: str) -> None:  # pragma: no cover - in the child
    import msgpack
    import msgpack_numpy
    import zenoh

    msgpack_numpy.patch()  # the client sends numpy arrays in msgpack-numpy's encoding, as the real server reads them

    conf = zenoh.Config()
    conf.insert_json5("mode", '"peer"')
    conf.insert_json5("listen/endpoints", json.dumps([f"tcp/127.0.0.1:{PORT}"]))
    conf.insert_json5("scouting/multicast/enabled", "false")
    conf.insert_json5("scouting/gossip/enabled", "false")
    session = zenoh.open(conf)
    commands: list[list[float]] = []
    enabled: list[str] = []
    position = LEG_POSE + [0.0] * 20  # [deg], 32 joints

    def info(query: Any) -> None:
        query.reply(zenoh.Sample(query.key_expr, msgpack.packb({"robot": "fake GR1T1"})))

    def enable(query: Any) -> None:
        enabled.append(msgpack.unpackb(query.value.payload))
        query.reply(zenoh.Sample(query.key_expr, msgpack.packb("OK")))

    handles = [
        session.declare_queryable(f"{namespace}/robot/info", info),
        session.declare_queryable(f"{namespace}/control/enable", enable),
        session.declare_subscriber(
            f"{namespace}/control/joints/position",
            lambda s: commands.append([float(v) for v in msgpack.unpackb(s.payload)]),
        ),
    ]
    state = session.declare_publisher(f"{namespace}/joint/position")
    stop = threading.Event()

    def publish() -> None:
        while not stop.is_set():
            state.put(msgpack.packb(list(position)))
            time.sleep(0.005)

    threading.Thread(target=publish, daemon=True).start()
    conn.send("ready")
    conn.recv()  # the parent asks for what was received, then the child stops
    stop.set()
    time.sleep(0.05)
    conn.send({"commands": list(commands), "enabled": list(enabled)})
    del handles
    session.close()


class FakeGrxServer:
    """The fake server's process: ``received()`` stops it and returns the commands and enable calls."""

    def __init__(self, namespace: str = "gr") -> None:
        ctx = mp.get_context("spawn")
        self._conn, theirs = ctx.Pipe()
        self._process = ctx.Process(target=_serve, args=(theirs, namespace), daemon=True)
        self._process.start()
        theirs.close()
        if not self._conn.poll(20.0) or self._conn.recv() != "ready":
            self.close()
            raise RuntimeError("the fake GRx server did not start")
        self._received: dict | None = None

    def received(self) -> dict:
        """``{"commands": [[deg] * 32, ...], "enabled": [...]}``; the server stops publishing."""
        if self._received is None:
            self._conn.send("report")
            self._received = self._conn.recv() if self._conn.poll(10.0) else {"commands": [], "enabled": []}
        return self._received

    def close(self) -> None:
        if self._process.is_alive():
            self._process.join(3.0)
        if self._process.is_alive():
            self._process.kill()
            self._process.join(3.0)
        self._conn.close()
