"""The grx backend against a local fake GRx server (a Zenoh peer on 127.0.0.1:7447)."""

from __future__ import annotations

import gc
import json
import socket
import threading
import time

import numpy as np
import pytest

pytest.importorskip("fourier_grx_client", reason="the grx extra is not installed")
import msgpack
import zenoh

from harmon.execute.adapters import AdapterError, UnsupportedCommandError, make_adapter, stream_plan
from harmon.execute.plan import plan_execution
from harmon.robots import load_robot
from tests.robot_motions import straight_walk, wave

ROBOT = load_robot("gr1t1")
PORT = 7447  # the client always connects to this port
LEG_POSE = [0.0, 0.0, -15.0, 30.0, -15.0, 0.0] * 2  # [deg] what the fake robot's legs report


class FakeGrxServer:
    """Answers ``robot/info`` and ``control/enable``, publishes joint states, records position commands."""

    def __init__(self, namespace: str = "gr") -> None:
        conf = zenoh.Config()
        conf.insert_json5("mode", '"peer"')
        conf.insert_json5("listen/endpoints", json.dumps([f"tcp/127.0.0.1:{PORT}"]))
        conf.insert_json5("scouting/multicast/enabled", "false")
        conf.insert_json5("scouting/gossip/enabled", "false")
        self.session = zenoh.open(conf)
        self.commands: list[list[float]] = []
        self.enabled: list[str] = []
        self.position = LEG_POSE + [0.0] * 20  # [deg], 32 joints
        self._handles = [
            self.session.declare_queryable(f"{namespace}/robot/info", self._info),
            self.session.declare_queryable(f"{namespace}/control/enable", self._enable),
            self.session.declare_subscriber(f"{namespace}/control/joints/position", self._command),
        ]
        self._state = self.session.declare_publisher(f"{namespace}/joint/position")
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._publish, daemon=True)
        self._thread.start()

    def _info(self, query) -> None:
        query.reply(zenoh.Sample(query.key_expr, msgpack.packb({"robot": "fake GR1T1"})))

    def _enable(self, query) -> None:
        self.enabled.append(msgpack.unpackb(query.value.payload))
        query.reply(zenoh.Sample(query.key_expr, msgpack.packb("OK")))

    def _command(self, sample) -> None:
        self.commands.append(list(msgpack.unpackb(sample.payload)))

    def _publish(self) -> None:
        while not self._stop.is_set():
            self._state.put(msgpack.packb(list(self.position)))
            time.sleep(0.005)

    def close(self) -> None:
        self._stop.set()
        self._thread.join()
        for handle in [*self._handles, self._state]:
            handle.undeclare()
        self.session.close()
        # the listening socket goes only with the last reference to the session
        self._handles, self._state, self.session = [], None, None
        gc.collect()


def _port_free(wait_s: float = 3.0) -> bool:
    """Whether nothing listens on the port (a closing Zenoh session may take a moment to let go)."""
    deadline = time.monotonic() + wait_s
    while True:
        with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
            if s.connect_ex(("127.0.0.1", PORT)) != 0:
                return True
        if time.monotonic() > deadline:
            return False
        time.sleep(0.1)


@pytest.fixture
def server():
    if not _port_free():
        pytest.skip(f"port {PORT} is in use on this machine")
    fake = FakeGrxServer()
    time.sleep(0.2)
    yield fake
    _within(10.0, fake.close, fail=False)  # a Zenoh session that does not close is left to the process


def _within(seconds: float, fn, fail: bool = True):
    """``fn()`` in a helper thread; a test failure (not a hang) when it takes longer than ``seconds``."""
    outcome: dict = {}

    def run() -> None:
        try:
            outcome["value"] = fn()
        except BaseException as exc:
            outcome["error"] = exc

    worker = threading.Thread(target=run, daemon=True)
    worker.start()
    worker.join(seconds)
    if worker.is_alive():
        if fail:
            pytest.fail(f"{getattr(fn, '__name__', fn)} still running after {seconds:g} s")
        return None
    if "error" in outcome:
        raise outcome["error"]
    return outcome.get("value")


def test_upper_body_stream_reaches_the_robot_in_grx_order_and_degrees(server):
    plan = plan_execution(wave(seconds=0.6, frequency=1.0), ROBOT)
    robot = make_adapter("grx", plan, server_ip="127.0.0.1", enable=True, approach_s=0.1)

    def stream():
        with robot:
            return stream_plan(robot, plan, realtime=True)

    stats = _within(30.0, stream)
    time.sleep(0.2)
    assert server.enabled == ["ON"]
    sent = np.array(server.commands)  # (K, 32) [deg]
    assert sent.shape[1] == 32 and len(sent) >= stats.ticks
    assert np.allclose(sent[:, :12], LEG_POSE)  # legs held where the robot reports them
    elbow = ROBOT.spec.adapters.grx.joints.index("right_elbow_pitch_joint")
    expected = np.rad2deg(plan.upper_body.select(("right_elbow_pitch_joint",)).targets[-1, 0])
    streamed = sent[:, elbow]
    assert np.any(np.abs(streamed - expected) < 1e-6)  # the last target arrived, in degrees
    assert np.ptp(streamed) > 30.0  # the wave reached the elbow
    assert stats.realtime and stats.ticks == plan.timeline.num_ticks
    assert robot.summary()["targets_sent"] == stats.ticks


def test_walking_plan_is_refused_before_connecting():
    plan = plan_execution(straight_walk(0.5, seconds=2.0), ROBOT)
    robot = make_adapter("grx", plan, server_ip="127.0.0.1")
    with pytest.raises(UnsupportedCommandError, match="walking"):
        robot.check_plan(plan)
    assert not robot.is_connected


def test_no_server_is_a_clear_adapter_error():
    if not _port_free():
        pytest.skip(f"port {PORT} is in use on this machine")
    plan = plan_execution(wave(seconds=0.5), ROBOT)
    robot = make_adapter("grx", plan, server_ip="127.0.0.1")
    with pytest.raises(AdapterError, match="no robot server at 127.0.0.1"):
        robot.connect()


def test_a_session_that_never_closes_does_not_hang_disconnect(monkeypatch, caplog):
    import harmon.execute.adapters.grx as grx

    class Stuck:
        def close(self):
            threading.Event().wait()  # what a Zenoh session sometimes does

    monkeypatch.setattr(grx, "CLOSE_S", 0.3)
    robot = make_adapter("grx", plan_execution(wave(seconds=0.5), ROBOT), server_ip="127.0.0.1")
    robot._client, robot._connected = Stuck(), True
    started = time.monotonic()
    robot.disconnect()
    assert time.monotonic() - started < 2.0 and not robot.is_connected
    assert "closing the session did not finish within 0.3 s" in caplog.text


def test_execute_without_a_robot_is_one_line_and_leaves_no_folder(tmp_path, capsys):
    if not _port_free():
        pytest.skip(f"port {PORT} is in use on this machine")
    from harmon.cli import main
    from harmon.io.motion_file import save_robot_motion

    save_robot_motion(wave(seconds=0.5), tmp_path / "motion.npz")
    out = tmp_path / "new" / "run"
    code = main(["execute", str(tmp_path), "--out", str(out), "--robot-backend", "grx", "--grx-server", "127.0.0.1"])
    err = capsys.readouterr().err
    assert code == 2 and err.splitlines() == [
        "harmon: error: grx: no robot server at 127.0.0.1 (namespace 'gr'): Failed to connect to the robot server."
        " Please make sure the server is running."
    ]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["motion.npz"]  # neither new/ nor new/run/
