"""The batch runner: many independent jobs (solves, benchmark instances) over worker processes.

Each job is a picklable callable with its arguments; results come back as they finish, in
completion order, each with its job's key. A job that raises is reported as a failure with its
message, never as the end of the batch; Ctrl-C cancels the jobs not yet started. Workers are
separate processes (HiGHS holds the GIL while it solves), so ``workers`` times each job's
solver threads should not exceed the cores.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Hashable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Job:
    key: Hashable
    fn: Callable[..., Any]
    args: tuple[Any, ...] = ()


@dataclass(frozen=True)
class Done:
    key: Hashable
    value: Any = None
    error: str | None = None
    """``Type: message`` of the exception the job raised (``value`` is then ``None``)."""

    @property
    def ok(self) -> bool:
        return self.error is None


def default_workers() -> int:
    """The cores this process may run on."""
    if hasattr(os, "sched_getaffinity"):
        return len(os.sched_getaffinity(0)) or 1
    return os.cpu_count() or 1


def run_batch(jobs: Sequence[Job], workers: int | None = None) -> Iterator[Done]:
    """Run ``jobs`` on ``workers`` processes (default: one per core); ``workers == 1`` runs
    them in this process, in order (debuggable, no pickling)."""
    workers = max(1, min(workers or default_workers(), len(jobs) or 1))
    if workers == 1:
        for job in jobs:
            yield _run(job)
        return
    with ProcessPoolExecutor(max_workers=workers) as pool:
        pending: dict[Future[Any], Job] = {}
        queue = list(jobs)
        try:
            while queue or pending:
                while queue and len(pending) < workers:
                    job = queue.pop(0)
                    pending[pool.submit(job.fn, *job.args)] = job
                finished, _ = wait(pending, return_when=FIRST_COMPLETED)
                for fut in finished:
                    job = pending.pop(fut)
                    exc = fut.exception()
                    if exc is None:
                        yield Done(job.key, fut.result())
                    else:
                        yield Done(job.key, error=f"{type(exc).__name__}: {exc}")
        except BaseException:
            for fut in pending:
                fut.cancel()
            pool.shutdown(wait=False, cancel_futures=True)
            raise


def _run(job: Job) -> Done:
    try:
        return Done(job.key, job.fn(*job.args))
    except Exception as exc:
        return Done(job.key, error=f"{type(exc).__name__}: {exc}")
