"""The batch runner: local process pool, in-process path, a dask cluster, per-job peak memory."""

from __future__ import annotations

import os
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from uavdsl.batch import Done, Job, peak_rss_mb, run_batch

# Jobs are module-level so that worker processes can unpickle them by reference.


def _square(x: int) -> int:
    if x == 3:
        raise ValueError("three")
    return x * x


def _pid(_: int) -> int:
    return os.getpid()


def _peak_after(mib: int) -> float:
    """Peak RSS of the job's process after holding ``mib`` MiB (0: nothing)."""
    ballast = bytearray(mib * 2**20)  # zero-filled, so every page is touched
    peak = peak_rss_mb()
    del ballast
    return peak


SQUARES = [Job(x, _square, (x,)) for x in range(6)]


def _check_squares(done: list[Done]) -> None:
    by_key = {d.key: d for d in done}
    assert len(done) == 6 and set(by_key) == set(range(6))
    assert [by_key[x].value for x in (0, 1, 2, 4, 5)] == [0, 1, 4, 16, 25]
    assert all(by_key[x].ok for x in (0, 1, 2, 4, 5))
    assert by_key[3].error == "ValueError: three"
    assert by_key[3].value is None and not by_key[3].ok


# --- local ------------------------------------------------------------------------------------


def test_pool_reports_every_job_and_the_error() -> None:
    _check_squares(list(run_batch(SQUARES, 2)))


def test_pool_runs_each_job_in_a_fresh_process() -> None:
    pids = [d.value for d in run_batch([Job(i, _pid, (i,)) for i in range(4)], 2)]
    assert len(set(pids)) == 4 and os.getpid() not in pids


class _Hang(Exception):
    """A job waited far longer than any run of this test needs."""


def _die_beside_three(x: int, folder: str) -> int:
    """Job 2 kills its own process, like the kernel's OOM killer would, while job 3 runs beside
    it: the two meet at the FIFO ``three`` (opening one end blocks until the other end is
    opened), then 2 dies and 3 waits at the FIFO ``never``, which nobody opens, until the pool
    ends its worker. The other jobs return at once. No clock is involved: the alarm only
    turns a hang (e.g. 3 never starting) into this job's error."""
    import signal

    if x in (2, 3):

        def hang(signum: int, frame: Any) -> None:
            raise _Hang(f"job {x} waited 120 s")

        signal.signal(signal.SIGALRM, hang)
        signal.alarm(120)
    if x == 2:
        Path(folder, "three").open("rb").close()  # returns once job 3 has opened it too
        os.kill(os.getpid(), signal.SIGKILL)
    if x == 3:
        Path(folder, "three").open("wb").close()
        Path(folder, "never").open("rb").close()
    return x


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs named pipes")
def test_a_worker_killed_mid_batch_fails_its_jobs_only_and_the_batch_goes_on(
    tmp_path: Path,
) -> None:
    """Two workers: 0 and 1 run first, then 2 and 3 together (a job starts when one ends);
    2 dies while 3 runs, so exactly those two fail, and 4 and 5 run on a fresh pool."""
    from uavdsl.batch import DIED

    os.mkfifo(tmp_path / "three")
    os.mkfifo(tmp_path / "never")
    jobs = [Job(i, _die_beside_three, (i, str(tmp_path))) for i in range(6)]
    done = {d.key: d for d in run_batch(jobs, 2)}
    assert set(done) == set(range(6))  # every job reported
    assert {k: d.error for k, d in done.items() if not d.ok} == {2: DIED, 3: DIED}
    assert [done[k].value for k in (0, 1, 4, 5)] == [0, 1, 4, 5]  # the batch went on


def test_one_worker_runs_in_this_process_in_order() -> None:
    done = list(run_batch(SQUARES, 1))
    assert [d.key for d in done] == list(range(6))
    _check_squares(done)
    assert [d.value for d in run_batch([Job("a", _pid, (0,))], 1)] == [os.getpid()]


@pytest.mark.skipif(sys.platform == "win32", reason="no resource module")
def test_peak_rss_is_the_jobs_own() -> None:
    parent_ballast = bytearray(100 * 2**20)  # a big parent must not inflate the jobs' peaks
    assert peak_rss_mb() > 100
    done = {
        d.key: d.value
        for d in run_batch([Job(0, _peak_after, (0,)), Job(50, _peak_after, (50,))], 2)
    }
    del parent_ballast
    assert 45 < done[50] - done[0] < 60
    assert done[0] < peak_rss_mb() - 90


# --- dask -------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def scheduler() -> Iterator[str]:
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        yield cluster.scheduler_address


def test_dask_reports_every_job_and_the_error(scheduler: str) -> None:
    _check_squares(list(run_batch(SQUARES, dask=scheduler)))


def test_dask_keeps_job_keys_and_runs_identical_jobs(scheduler: str) -> None:
    jobs = [Job(("same", i), _square, (4,)) for i in range(3)]
    done = list(run_batch(jobs, dask=scheduler))
    assert {d.key for d in done} == {("same", 0), ("same", 1), ("same", 2)}
    assert [d.value for d in done] == [16, 16, 16]


class _FakeFuture:
    def __init__(self, fn: Any, args: tuple[Any, ...]) -> None:
        self.fn, self.args, self.status = fn, args, "pending"
        self.value: Any = None

    def run(self) -> None:
        self.value, self.status = self.fn(*self.args), "finished"

    def result(self) -> Any:
        return self.value


class _FakeDistributed:
    """A stand-in for ``distributed``: futures run one by one as ``as_completed`` hands them
    out, and the most submitted-but-not-handed-out futures at any moment is recorded — the
    number of jobs the cluster could have run at once."""

    def __init__(self) -> None:
        self.in_flight = 0
        self.most = 0

    def Client(self, address: str, set_as_default: bool) -> Any:
        fake = self

        class Client:
            loop = None

            def __enter__(self) -> Client:
                return self

            def __exit__(self, *exc: object) -> None:
                return None

            def submit(self, fn: Any, *args: Any, key: str, pure: bool) -> _FakeFuture:
                fake.in_flight += 1
                fake.most = max(fake.most, fake.in_flight)
                return _FakeFuture(fn, args)

            def cancel(self, futures: list[_FakeFuture]) -> None:
                return None

        return Client()

    def as_completed(self, loop: object) -> Any:
        fake = self

        class Completed:
            def __init__(self) -> None:
                self.queue: list[_FakeFuture] = []

            def add(self, fut: _FakeFuture) -> None:
                self.queue.append(fut)

            def __iter__(self) -> Iterator[_FakeFuture]:
                while self.queue:
                    fut = self.queue.pop(0)
                    fut.run()
                    fake.in_flight -= 1
                    yield fut

        return Completed()


@pytest.mark.parametrize("workers", [1, 2, None])
def test_dask_workers_limits_the_jobs_running_at_once(
    workers: int | None, monkeypatch: pytest.MonkeyPatch
) -> None:
    fake = _FakeDistributed()
    monkeypatch.setitem(sys.modules, "distributed", fake)
    done = list(run_batch([Job(i, _square, (i + 4,)) for i in range(5)], workers, dask="fake"))
    assert sorted(d.key for d in done) == list(range(5))
    assert fake.most == (workers or 5)  # None: every job is submitted, the cluster schedules


def test_dask_missing_says_how_to_install(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "distributed", None)  # makes `import distributed` fail
    with pytest.raises(RuntimeError, match=r"pip install 'uavdsl\[dask\]'"):
        list(run_batch(SQUARES, dask="tcp://127.0.0.1:1"))
