"""Running a batch's tasks as Ray tasks on an existing cluster (``pip install "harmon[ray]"``).

Every node must see the inputs and the output folder at the same paths (shared storage) and have
Harmon installed in the same environment; the driver only sends paths and collects the results.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Iterator
from typing import TypeVar

from harmon.errors import InputError, MissingDependencyError

T = TypeVar("T")
R = TypeVar("R")


def connect(address: str) -> None:
    """Join the Ray cluster at ``address``: a head ("HOST:6379"), "auto" (the cluster this machine
    belongs to) or "local" (a runtime started here); an already initialised Ray is used as it is.
    No cluster there is an :class:`InputError` saying what to do, before anything is written."""
    try:
        import ray
    except ImportError:
        raise MissingDependencyError("--ray", 'Ray: pip install "harmon[ray]"') from None
    if ray.is_initialized():
        return
    try:
        ray.init(address=address, log_to_driver=False, logging_level=logging.ERROR)
    except ConnectionError:
        raise InputError(
            f"--ray {address}",
            "no Ray cluster there: start one (ray start --head) and give its HOST:6379, or use --ray local",
        ) from None


def ray_results(work: Callable[[T], R], tasks: list[T]) -> Iterator[R]:
    """Results of ``work`` on each task as they finish, on the cluster :func:`connect` joined."""
    import ray

    remote = ray.remote(num_cpus=1)(work)
    pending = [remote.remote(t) for t in tasks]
    while pending:
        ready, pending = ray.wait(pending, num_returns=1)
        yield ray.get(ready[0])


__all__ = ["connect", "ray_results"]
