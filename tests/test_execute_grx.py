"""The grx backend against a local fake GRx server (a Zenoh peer on 127.0.0.1:7447)."""

from __future__ import annotations

import socket
import threading
import time

import numpy as np
import pytest

pytest.importorskip("fourier_grx_client", reason="the grx extra is not installed")

from harmon.execute.adapters import AdapterError, UnsupportedCommandError, make_adapter, stream_plan
from harmon.execute.plan import plan_execution
from harmon.robots import load_robot
from tests.grx_server import LEG_POSE, PORT, FakeGrxServer
from tests.robot_motions import straight_walk, wave

ROBOT = load_robot("gr1t1")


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
    yield fake
    fake.received()
    fake.close()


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


@pytest.mark.slow
def test_upper_body_stream_reaches_the_robot_in_grx_order_and_degrees(server):
    plan = plan_execution(wave(seconds=0.6, frequency=1.0), ROBOT)
    robot = make_adapter("grx", plan, ROBOT, server_ip="127.0.0.1", enable=True, approach_s=0.1)

    def stream():
        with robot:
            return stream_plan(robot, plan, realtime=True)

    stats = _within(30.0, stream)
    time.sleep(0.2)
    received = server.received()
    assert received["enabled"] == ["ON"]
    sent = np.array(received["commands"])  # (K, 32) [deg]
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
    robot = make_adapter("grx", plan, ROBOT, server_ip="127.0.0.1")
    with pytest.raises(UnsupportedCommandError, match="walking"):
        robot.check_plan(plan)
    assert not robot.is_connected


def test_no_server_is_a_clear_adapter_error():
    if not _port_free():
        pytest.skip(f"port {PORT} is in use on this machine")
    plan = plan_execution(wave(seconds=0.5), ROBOT)
    robot = make_adapter("grx", plan, ROBOT, server_ip="127.0.0.1")
    with pytest.raises(AdapterError, match="no robot server at 127.0.0.1"):
        robot.connect()


def test_a_client_process_that_never_answers_is_killed(monkeypatch, caplog):
    import harmon.execute.adapters.grx_process as gp

    monkeypatch.setattr(gp, "CLOSE_S", 0.3)
    stuck = gp.GrxProcess("gr", "127.0.0.1")
    ctx = gp.mp.get_context("spawn")
    ours, theirs = ctx.Pipe()
    stuck._process = ctx.Process(target=time.sleep, args=(60,), daemon=True)  # what a deadlocked session does
    stuck._process.start()
    stuck._conn = ours
    started = time.monotonic()
    stuck.close()
    assert time.monotonic() - started < 3.0 and not stuck.alive
    assert "was killed" in caplog.text
    theirs.close()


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
