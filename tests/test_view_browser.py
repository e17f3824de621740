"""``harmon view`` driven in headless Chromium: the robot is drawn, scrubbing moves it, Ctrl-C stops it."""

from __future__ import annotations

import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request

import numpy as np
import pytest

from tests.browser import browser_page, free_port, harmon_process, red_green, require_chromium, screenshot

pytestmark = [pytest.mark.slow, pytest.mark.browser]

TEXT = "a person waves with the right hand and nods <b>twice</b>"
SCENE = {"x": 0, "y": 40, "width": 560, "height": 600}  # the 3D view left of the side panel
VIEWPORT = (1000, 680)  # small: the page draws with software WebGL


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    require_chromium()
    root = tmp_path_factory.mktemp("view")
    for name, mode in (("harmon", "harmon"), ("vlm", "vlm-only")):
        done = subprocess.run(
            [
                sys.executable,
                "-m",
                "harmon",
                "generate",
                TEXT,
                "--out",
                str(root / name),
                "--no-render",
                "--mode",
                mode,
            ],
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert done.returncode == 0, done.stderr
    return root


def _wait_for_robots(page, timeout=180.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        image = screenshot(page, SCENE)
        red, green = red_green(image)
        if red > 150 and green > 150:
            return image
        time.sleep(0.5)
    raise AssertionError(f"no red and green robot pixels in the 3D view (red {red}, green {green})")


def _settled(page, timeout=30.0):
    """A screenshot of the 3D view once two in a row agree (the scene has caught up)."""
    last = screenshot(page, SCENE)
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        time.sleep(0.3)
        image = screenshot(page, SCENE)
        if np.abs(image.astype(int) - last.astype(int)).max() < 10:
            return image
        last = image
    return last


def _raw(port: int, data: bytes) -> bytes:
    with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
        s.sendall(data)
        try:
            return s.recv(4096)
        except TimeoutError:
            return b""


def test_viewer_page_draws_both_runs_and_scrubbing_moves_them(runs, tmp_path):
    port = free_port()
    args = ["view", str(runs / "harmon"), str(runs / "vlm"), "--port", str(port)]
    with harmon_process(args, "http://") as (proc, line):
        assert f"http://127.0.0.1:{port}/" in line and "2 run(s)" in line
        # malformed requests first: the viewer must go on serving
        _raw(port, b"NONSENSE\r\n\r\n")
        _raw(port, b"GET /../../../../etc/passwd HTTP/1.1\r\nHost: x\r\n\r\n")
        try:
            body = urllib.request.urlopen(f"http://127.0.0.1:{port}/..%2f..%2f..%2fetc%2fpasswd", timeout=10).read()
        except urllib.error.HTTPError:
            body = b""
        assert b"root:" not in body
        with browser_page(tmp_path / "profile", *VIEWPORT) as (page, errors):
            page.goto(f"http://127.0.0.1:{port}/")
            page.wait_for_selector(".harmon-readout")
            assert "frame" in page.locator(".harmon-readout").inner_text()
            # Pause, as a click event on the button: while the motion plays the panel updates every frame, and
            # on a busy machine Playwright may never find the button at rest for a pointer click
            page.get_by_role("button", name="Pause").dispatch_event("click")  # software WebGL: slow while playing
            page.get_by_role("button", name="Play").wait_for()
            first = _wait_for_robots(page)
            red, green = red_green(first)
            assert red > 150 and green > 150
            # the description is shown as text, never as markup
            texts = page.locator(".harmon-text").all_inner_texts()
            assert TEXT in texts and page.locator(".harmon-text b").count() == 0
            assert page.locator(".harmon-action").count() >= 2  # wave and nod on the timeline
            frame = page.locator("input[inputmode=decimal]").first
            frame.fill("0")
            frame.press("Enter")
            page.wait_for_selector(".harmon-readout:has-text('frame 0 /')")
            still = _settled(page)
            frame.fill("60")
            frame.press("Enter")
            page.wait_for_selector(".harmon-readout:has-text('frame 60 /')")
            moved = _settled(page)
            assert np.abs(moved.astype(int) - still.astype(int)).max(axis=2).__gt__(40).sum() > 200
            page.screenshot(path=str(tmp_path / "viewer.png"))
            assert not errors, errors
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=30)
        assert proc.returncode == 0, err
        assert "stopped" in out and "Traceback" not in err


def test_sigterm_stops_the_viewer_in_one_line_without_claiming_an_output(runs):
    port = free_port()
    with harmon_process(["view", str(runs / "harmon"), "--port", str(port)], "http://") as (proc, _):
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
    assert proc.returncode == 143 and err.strip().splitlines() == ["harmon: terminated: stopped by SIGTERM"], err


def test_export_page_plays_offline(runs, tmp_path):
    page_file = tmp_path / "share" / "page.html"
    done = subprocess.run(
        [sys.executable, "-m", "harmon", "view", str(runs / "harmon"), "--export", str(page_file)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    assert page_file.stat().st_size > 100_000 and not list(page_file.parent.glob(".*tmp"))
    with browser_page(tmp_path / "profile", *VIEWPORT) as (page, errors):
        page.goto(page_file.as_uri())
        image = _wait_for_robots(page)
        assert min(red_green(image)) > 150
        assert not errors, errors
