"""Headless Chromium for the end-to-end tests: Debian's /usr/bin/chromium driven by Playwright.

Playwright never downloads a browser here: it starts the system Chromium (installed by ``.ci/run``)
with a fresh profile folder. Tests skip with a reason when Chromium or Playwright is missing.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

CHROMIUM = os.environ.get("HARMON_CHROMIUM", "/usr/bin/chromium")
WAIT_MS = 180_000  # [ms] the longest a step of a page may take before a test fails
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]


def require_chromium() -> str:
    path = CHROMIUM if Path(CHROMIUM).is_file() else shutil.which("chromium")
    if not path:
        pytest.skip("Chromium not installed (apt-get install chromium; .ci/run installs it)")
    pytest.importorskip("playwright.sync_api", reason="playwright not installed (pip install -e '.[test]')")
    return path


@contextlib.contextmanager
def browser_page(profile: Path, width: int = 1400, height: int = 900) -> Iterator[tuple[object, list[str]]]:
    """A Chromium page with a fresh profile; yields (page, console errors and page errors)."""
    from playwright.sync_api import sync_playwright

    path = require_chromium()
    errors: list[str] = []
    with sync_playwright() as p:
        context = p.chromium.launch_persistent_context(
            str(profile), executable_path=path, headless=True, args=FLAGS, viewport={"width": width, "height": height}
        )
        try:
            page = context.pages[0] if context.pages else context.new_page()
            # software WebGL on a busy machine can take a minute to draw the first frames: each wait may
            # take that long (a check that fails still fails, only later)
            page.set_default_timeout(WAIT_MS)
            page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
            page.on("pageerror", lambda e: errors.append(str(e)))
            yield page, errors
        finally:
            context.close()


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@contextlib.contextmanager
def harmon_process(args: list[str], ready: str, timeout: float = 120.0) -> Iterator[tuple[subprocess.Popen, str]]:
    """``harmon ARGS`` running; yields (process, its first stdout line containing ``ready``)."""
    env = {**os.environ, "COLUMNS": "250", "PYTHONUNBUFFERED": "1"}
    proc = subprocess.Popen(
        [sys.executable, "-m", "harmon", *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env
    )
    try:
        deadline = time.monotonic() + timeout
        line = ""
        while time.monotonic() < deadline:
            line = proc.stdout.readline()
            if ready in line or (not line and proc.poll() is not None):
                break
        if ready not in line:
            proc.kill()
            raise AssertionError(f"harmon {' '.join(args)} did not start: {line!r} {proc.stderr.read()}")
        yield proc, line
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(timeout=10)


def red_green(image: np.ndarray) -> tuple[int, int]:
    """Pixels of the robot's red left arm and green right arm in an RGB screenshot."""
    r, g, b = (image[..., k].astype(int) for k in range(3))
    red = (r > 110) & (r > 2 * g) & (r > 2 * b)
    green = (g > 90) & (g > 1.6 * r) & (g > 1.6 * b)
    return int(red.sum()), int(green.sum())


def screenshot(page, clip: dict | None = None) -> np.ndarray:
    from io import BytesIO

    from PIL import Image

    return np.asarray(Image.open(BytesIO(page.screenshot(clip=clip))).convert("RGB"))
