"""Running the tasks of a batch: serially, on local worker processes, or as Ray tasks.

``work`` is a plain top-level function of one picklable task returning a picklable result, so a
serial run, local processes and Ray workers run exactly the same code. Results come in the order
the tasks finish. A task carries its robot as a reference (``RobotModel.reference``: a built-in
name or a spec's absolute path, since workers may run elsewhere); :func:`worker_robot` loads it
once per process.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from concurrent.futures import ProcessPoolExecutor, as_completed
from functools import cache
from multiprocessing import get_context
from typing import TYPE_CHECKING, TypeVar

if TYPE_CHECKING:
    from harmon.robots import RobotModel

T = TypeVar("T")
R = TypeVar("R")


def run_local(work: Callable[[T], R], tasks: list[T], jobs: int = 1) -> Iterator[R]:
    """Results of ``work`` on each task, in this process (``jobs`` 1) or on ``jobs`` spawned processes."""
    if jobs <= 1:
        yield from (work(t) for t in tasks)
        return
    with ProcessPoolExecutor(max_workers=jobs, mp_context=get_context("spawn")) as pool:
        futures = [pool.submit(work, t) for t in tasks]
        for future in as_completed(futures):
            yield future.result()


def run_tasks(work: Callable[[T], R], tasks: list[T], *, jobs: int = 1, ray_address: str | None = None) -> Iterator[R]:
    """Results of ``work`` on each task: on Ray when ``ray_address`` is given, else locally with
    ``jobs`` processes. The cluster is joined now (no cluster there is an ``InputError``), so a
    caller that calls this before writing anything writes nothing when Ray is not there."""
    if ray_address is not None:
        from harmon.batch.ray_backend import connect, ray_results

        connect(ray_address)
        return ray_results(work, tasks)
    return run_local(work, tasks, jobs)


@cache
def worker_robot(reference: str) -> RobotModel:
    """The robot of a batch's tasks in this process, loaded once from its reference."""
    from harmon.robots import load_robot

    return load_robot(reference)


__all__ = ["run_local", "run_tasks", "worker_robot"]
