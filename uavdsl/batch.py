"""The batch runner: many independent jobs (solves, benchmark instances) over worker processes.

Each job is a picklable callable with its arguments; results come back as they finish, in
completion order, each with its job's key. A job that raises is reported as a failure with its
message, never as the end of the batch; Ctrl-C cancels the jobs not yet started. Workers are
separate processes (HiGHS holds the GIL while it solves), so ``workers`` times each job's
solver threads should not exceed the cores.

Locally every job runs in a fresh process (``max_tasks_per_child=1``), so :func:`peak_rss_mb`
called inside a job is that job's own peak memory, not the peak of an earlier job or of the
parent. The processes are forked from a small ``forkserver`` process: ``fork`` can't be used
with ``max_tasks_per_child``, and a ``spawn`` child inherits the parent's peak RSS through the
``fork`` + ``exec`` that starts it, so big parents (notebooks) would inflate every job's peak.
The forkserver keeps the ``sys.path`` of the moment it started, once per interpreter.

With ``dask=ADDRESS`` the jobs go to a ``dask.distributed`` cluster instead (``pip install
'uavdsl[dask]'``). Dask workers are long-lived, so there a job's :func:`peak_rss_mb` is its
worker's peak so far.
"""

from __future__ import annotations

import multiprocessing
import os
import sys
import uuid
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


def peak_rss_mb() -> float:
    """This process's peak resident set size in MiB (Unix only); inside a local batch job,
    that job's own peak, since each job gets a fresh process."""
    import resource

    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    # Linux reports KiB, macOS bytes.
    return peak / 2**20 if sys.platform == "darwin" else peak / 2**10


def run_batch(
    jobs: Sequence[Job],
    workers: int | None = None,
    *,
    dask: str | None = None,
    isolate: bool = False,
) -> Iterator[Done]:
    """Run ``jobs`` on ``workers`` processes (default: one per core); ``workers == 1`` runs
    them in this process, in order (debuggable, no pickling), unless ``isolate`` asks for a
    fresh process per job anyway (e.g. to measure each job's memory). With ``dask``, the
    address of a ``dask.distributed`` scheduler, they run on that cluster instead, at most
    ``workers`` at once if given (else all are submitted and the cluster schedules them)."""
    if dask is not None:
        yield from _run_dask(jobs, workers, dask)
        return
    workers = max(1, min(workers or default_workers(), len(jobs) or 1))
    if workers == 1 and not isolate:
        for job in jobs:
            yield _run(job)
        return
    queue = list(jobs)
    while queue:  # a fresh pool after a worker died: the rest of the batch still runs
        yield from _run_pool(queue, workers)


#: The error of the jobs that were running when a worker process died.
DIED = "its worker process died (killed by a signal, e.g. out of memory)"


def _run_pool(queue: list[Job], workers: int) -> Iterator[Done]:
    """Run jobs from ``queue`` (consumed) on one pool until it is empty or a worker dies; the
    jobs running then are reported with :data:`DIED` (which of them died cannot be told)."""
    from concurrent.futures.process import BrokenProcessPool

    with ProcessPoolExecutor(
        max_workers=workers, mp_context=_mp_context(), max_tasks_per_child=1
    ) as pool:
        pending: dict[Future[Any], Job] = {}
        try:
            while queue or pending:
                while queue and len(pending) < workers:
                    job = queue.pop(0)
                    try:
                        pending[pool.submit(job.fn, *job.args)] = job
                    except BrokenProcessPool:
                        queue.insert(0, job)
                        break
                finished, _ = wait(pending, return_when=FIRST_COMPLETED)
                broken = False
                for fut in finished:
                    job = pending.pop(fut)
                    exc = fut.exception()
                    if exc is None:
                        yield Done(job.key, fut.result())
                    elif isinstance(exc, BrokenProcessPool):
                        broken = True
                        yield Done(job.key, error=DIED)
                    else:
                        yield Done(job.key, error=_describe(exc))
                if broken:
                    for job in pending.values():
                        yield Done(job.key, error=DIED)
                    pending.clear()
                    return
        except BaseException:
            for fut in pending:
                fut.cancel()
            pool.shutdown(wait=False, cancel_futures=True)
            raise


def _mp_context() -> multiprocessing.context.BaseContext:
    """``forkserver`` where there is one (see the module docstring), else ``spawn``."""
    method = "forkserver" if "forkserver" in multiprocessing.get_all_start_methods() else "spawn"
    return multiprocessing.get_context(method)


def _run_dask(jobs: Sequence[Job], workers: int | None, address: str) -> Iterator[Done]:
    """``run_batch`` on the ``dask.distributed`` scheduler at ``address``."""
    try:
        import distributed
    except ImportError as exc:
        raise RuntimeError(
            "run_batch(dask=...) needs dask.distributed: pip install 'uavdsl[dask]'"
        ) from exc
    limit = workers or len(jobs)
    batch = uuid.uuid4().hex
    queue = list(enumerate(jobs))
    # Not the default client: this one is private to the batch and closed with it.
    # distributed's Client, as_completed and cancel are untyped, hence the ignores.
    client = distributed.Client(address, set_as_default=False)  # type: ignore[no-untyped-call]
    with client:
        pending: dict[distributed.Future[Any], Job] = {}
        completed = distributed.as_completed(loop=client.loop)  # type: ignore[no-untyped-call]

        def submit() -> None:
            i, job = queue.pop(0)
            # Unique key and pure=False: identical jobs (same fn, same args) still all run.
            fut = client.submit(job.fn, *job.args, key=f"uavdsl-{batch}-{i}", pure=False)
            pending[fut] = job
            completed.add(fut)  # type: ignore[no-untyped-call]

        try:
            while queue and len(pending) < limit:
                submit()
            for fut in completed:
                job = pending.pop(fut)
                if queue:
                    submit()
                yield _dask_done(job, fut)
        except BaseException:
            if pending:
                client.cancel(list(pending))  # type: ignore[no-untyped-call]
            raise


def _dask_done(job: Job, fut: Any) -> Done:
    """The ``Done`` of a finished, failed or cancelled (e.g. by the scheduler) dask future."""
    if fut.status == "finished":
        try:
            return Done(job.key, fut.result())
        except Exception as exc:  # the result could not be fetched or unpickled
            return Done(job.key, error=_describe(exc))
    if fut.status == "cancelled":
        return Done(job.key, error="CancelledError: cancelled by the dask cluster")
    return Done(job.key, error=_describe(fut.exception()))


def _describe(exc: BaseException) -> str:
    return f"{type(exc).__name__}: {exc}"


def _run(job: Job) -> Done:
    try:
        return Done(job.key, job.fn(*job.args))
    except Exception as exc:
        return Done(job.key, error=_describe(exc))
