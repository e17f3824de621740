"""Frames rendered in parallel: worker threads that each own a ``MotionRenderer`` and its GL context.

MuJoCo releases the GIL while it draws, and an OpenGL context belongs to the thread that made it
current, so each worker thread builds its own renderer once and keeps it: a pool is reused by
every later render of the same robot at the same size in the process (``shared_pool``), which
skips the model build and the GL set-up. Frames come back in order, at most ``window`` ahead of
the consumer, so a video encoder can take them as they come.
"""

from __future__ import annotations

import atexit
import logging
import os
import queue
import threading
from collections import OrderedDict
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import Future
from typing import Any, TypeVar

from harmon.render.scene import MotionRenderer
from harmon.robots.model import RobotModel
from harmon.robots.mujoco_model import build_model, mujoco

log = logging.getLogger(__name__)

T = TypeVar("T")
Job = Callable[[MotionRenderer], Any]
MAX_WORKERS = 4  # beyond this the GIL and the memory bandwidth of llvmpipe eat the gain
KEPT_POOLS = 2  # pools of other (robot, size) pairs kept alive before the oldest is closed


def default_workers() -> int:
    """Render threads to use: ``HARMON_RENDER_THREADS`` if set, else the usable cores (at most 4)."""
    env = os.environ.get("HARMON_RENDER_THREADS", "").strip()
    if env.isdigit() and int(env) > 0:
        return int(env)
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not on Linux
        cores = os.cpu_count() or 1
    return max(1, min(MAX_WORKERS, cores))


class _Worker(threading.Thread):
    def __init__(self, pool: RenderPool, name: str) -> None:
        super().__init__(name=name, daemon=True)
        self.pool = pool
        self.jobs: queue.SimpleQueue[tuple[Job, Future] | None] = queue.SimpleQueue()

    def run(self) -> None:
        renderer: MotionRenderer | None = None
        try:
            while True:
                item = self.jobs.get()
                if item is None:
                    return
                job, future = item
                if not future.set_running_or_notify_cancel():
                    continue
                try:
                    if renderer is None:
                        renderer = MotionRenderer(self.pool.robot, size=self.pool.size, model=self.pool.model())
                    future.set_result(job(renderer))
                except BaseException as exc:  # handed to the caller through the future
                    future.set_exception(exc)
        finally:
            if renderer is not None:
                renderer.close()


class RenderPool:
    """``workers`` threads rendering frames of ``robot`` at ``size`` px."""

    def __init__(self, robot: RobotModel, size: int, workers: int | None = None) -> None:
        self.robot = robot
        self.size = int(size)
        self.workers = workers or default_workers()
        self._threads: list[_Worker] = []
        self._next = 0
        self._lock = threading.Lock()
        self._model_lock = threading.Lock()
        self._model: mujoco.MjModel | None = None

    def model(self) -> mujoco.MjModel:
        """The render model, built once (meshes reduced once) and shared by every worker."""
        with self._model_lock:
            if self._model is None:
                self._model = build_model(self.robot)
            return self._model

    def _start(self) -> None:
        if not self._threads:
            self._threads = [_Worker(self, f"harmon-render-{k}") for k in range(self.workers)]
            for thread in self._threads:
                thread.start()

    def warm(self) -> None:
        """Have every worker make its renderer now, all at once (it is kept for later jobs)."""
        for future in self.prewarm():
            future.result()

    def prewarm(self) -> list[Future]:
        """Start making every worker's renderer without waiting (e.g. while another stage computes)."""
        return [self.submit(lambda r: None, worker=k) for k in range(self.workers)]

    def submit(self, job: Job, worker: int | None = None) -> Future:
        """Run ``job(renderer)`` on a worker (round robin unless ``worker`` is given)."""
        with self._lock:
            self._start()
            if worker is None:
                worker, self._next = self._next, (self._next + 1) % self.workers
            future: Future = Future()
            self._threads[worker % self.workers].jobs.put((job, future))
        return future

    def call(self, job: Callable[[MotionRenderer], T]) -> T:
        return self.submit(job).result()

    def map(self, jobs: Iterable[Job], window: int | None = None) -> Iterator[Any]:
        """Results of ``jobs`` in order; at most ``window`` (default 8 per worker) run ahead."""
        window = window or 8 * self.workers
        pending: list[Future] = []
        try:
            for job in jobs:
                pending.append(self.submit(job))
                if len(pending) >= window:
                    yield pending.pop(0).result()
            while pending:
                yield pending.pop(0).result()
        finally:
            for future in pending:
                future.cancel()

    def close(self) -> None:
        with self._lock:
            threads, self._threads = self._threads, []
        for thread in threads:
            thread.jobs.put(None)
        for thread in threads:
            thread.join(timeout=10)

    def __enter__(self) -> RenderPool:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


_pools: OrderedDict[tuple[str, int, int], RenderPool] = OrderedDict()
_pools_lock = threading.Lock()


def shared_pool(robot: RobotModel, size: int) -> RenderPool:
    """The process-wide pool for ``robot`` at ``size`` px (made on first use, closed at exit)."""
    model = robot
    key = (model.spec.name, int(size), id(model))
    with _pools_lock:
        pool = _pools.get(key)
        if pool is None:
            pool = _pools[key] = RenderPool(model, size)
            while len(_pools) > KEPT_POOLS:
                _, old = _pools.popitem(last=False)
                old.close()
        _pools.move_to_end(key)
        return pool


def _forget_pools_in_child() -> None:
    """A forked process has none of the parent's threads: its shared pools start anew."""
    global _pools_lock
    _pools.clear()
    _pools_lock = threading.Lock()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_forget_pools_in_child)


@atexit.register
def close_shared_pools() -> None:
    with _pools_lock:
        pools = list(_pools.values())
        _pools.clear()
    for pool in pools:
        pool.close()
