"""Files and processes of the CLI: interrupts, replacement, links, locks, full disks, exit codes.

Each section pins one promise of docs/cli.md: SIGINT/SIGTERM keep HiGHS's incumbent (or write
nothing), a re-solve replaces the old result only when complete and leaves no stale file,
nothing is written through a symbolic link or into a folder another solve is writing, a full
disk or an unwritable folder is exit 2 with the summary still printed, a returned point that
breaks the rows is never ``optimal``, ``--threads`` is bounded by the cores, every input or I/O
problem is exit 2, and ``verify`` / ``plot`` read only regular files of bounded size.
"""

from __future__ import annotations

import errno
import fcntl
import json
import os
import re
import shutil
import signal
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from uavdsl.cli.support import EXIT_INVALID, EXIT_OK, EXIT_SOLVER_ERROR, available_cores
from uavdsl.results import files
from uavdsl.results.files import OutputFolder, OutputLockedError, read_bounded
from uavdsl.solver.backend import RunRequest, RunResult, Termination
from uavdsl.solver.fake import FakeBackend
from uavdsl.solver.highs import LogStream, SolveSettings, solve_model
from uavdsl.solver.highs_backend import HighsBackend
from uavdsl.solver.interrupts import Interrupted, InterruptGuard, current_guard
from uavdsl.solver.selection import use_backend
from uavdsl.testing import invoke

DATA = Path(__file__).parent / "data" / "cli"
OUTPUT_FILES = {"solution.json", "trajectory.csv", "solver.log"}
ENOSPC_MESSAGE = "No space left on device"


# --- helpers ---------------------------------------------------------------------------------


def mission(tmp_path: Path, name: str = "tiny.yaml") -> Path:
    target = tmp_path / "missions" / name
    target.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(DATA / name, target)
    return target


def read_json(folder: Path) -> dict[str, Any]:
    data: dict[str, Any] = json.loads((folder / "solution.json").read_text(encoding="utf-8"))
    return data


def snapshot(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def hidden(directory: Path) -> list[str]:
    """Staging folders, lock files and temporary files a run might leave behind."""
    return sorted(p.name for p in directory.iterdir() if p.name.startswith("."))


def no_traceback(text: str) -> None:
    assert "Traceback" not in text, text
    assert "internal error" not in text, text


@pytest.fixture(scope="module")
def tiny_result(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A solved tiny mission (read-only for the tests: copy it before changing it)."""
    base = tmp_path_factory.mktemp("tiny-result")
    folder = base / "out"
    result = invoke("solve", mission(base), "-o", folder, "-q")
    assert result.exit_code == EXIT_OK, result.output
    return folder


def old_result(tmp_path: Path, tiny_result: Path, *extra: str) -> Path:
    """A copy of the tiny result, plus the named extra files, to be re-solved over."""
    folder = tmp_path / "out"
    shutil.copytree(tiny_result, folder)
    for name in extra:
        (folder / name).write_bytes(b"old " + name.encode())
    return folder


def cli_command(*args: str | Path) -> list[str]:
    return [sys.executable, "-m", "uavdsl.cli", *map(str, args)]


def big_mission(tmp_path: Path) -> Path:
    """tests/data/cli/big.yaml with a long time limit: HiGHS runs far longer than the tests."""
    text = (DATA / "big.yaml").read_text(encoding="utf-8")
    target = tmp_path / "big.yaml"
    target.write_text(text + "solver: {time_limit: 10 min}\n", encoding="utf-8")
    return target


# --- 1. interrupts keep the best plan --------------------------------------------------------


def interrupt_after_incumbent(
    tmp_path: Path, sig: signal.Signals, folder: Path, *flags: str
) -> tuple[int, str, str]:
    """Solve the big mission in a subprocess, send ``sig`` once progress shows an incumbent;
    (exit code, stdout, stderr). The mission's time limit is 10 min: only the signal ends the
    run within the test's timeout (pytest's ``timeout``)."""
    proc = subprocess.Popen(
        cli_command("solve", big_mission(tmp_path), "-o", folder, *flags),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=tmp_path,
    )
    assert proc.stderr is not None
    seen = []
    try:
        for line in proc.stderr:
            seen.append(line)
            if re.search(r"incumbent -?\d", line):  # progress: HiGHS holds a solution
                break
        else:
            pytest.fail("no incumbent in the progress:\n" + "".join(seen))
        proc.send_signal(sig)
        stdout, stderr = proc.communicate()
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    return proc.returncode, stdout, "".join(seen) + stderr


def assert_interrupted_plan(folder: Path, stderr: str, name: str) -> dict[str, Any]:
    assert {p.name for p in folder.iterdir()} == OUTPUT_FILES
    sol = read_json(folder)
    assert sol["mission_name"] == "cli-big"
    assert sol["status"] == "feasible"
    assert sol["termination"] == "interrupted"
    assert isinstance(sol["objective"], float)
    assert sol["objective"] == pytest.approx(sum(sol["objective_terms"].values()), abs=1e-6)
    assert sol["bound"] is not None and sol["bound"] >= sol["objective"] - 1e-6
    assert sol["gap"] is not None and sol["gap"] >= 0
    assert len(sol["uavs"]) == 2
    for uav in sol["uavs"]:
        assert len(uav["x"]) == len(sol["time_grid"]["t"]) > 1
    assert sum(len(u["visits"]) for u in sol["uavs"]) >= 1  # the route start flies a plan
    assert f"interrupted by {name}: kept the best plan found (feasible)" in stderr
    no_traceback(stderr)
    assert hidden(folder.parent) == []
    return sol


@pytest.mark.slow
def test_sigint_during_the_mip_writes_the_incumbent(tmp_path: Path) -> None:
    folder = tmp_path / "out"
    code, stdout, stderr = interrupt_after_incumbent(tmp_path, signal.SIGINT, folder)
    assert code == 130, stdout + stderr
    sol = assert_interrupted_plan(folder, stderr, "SIGINT")
    assert "cli-big: feasible" in stdout
    assert f"objective {sol['objective']:.6g}" in stdout
    log = (folder / "solver.log").read_text(encoding="utf-8")
    assert "Solving report" in log
    # HiGHS stopped at its next interrupt check, not at the time limit
    assert re.search(r"Status\s+Interrupted by user", log), log[-2000:]


@pytest.mark.slow
def test_sigterm_during_a_forced_resolve_replaces_the_old_result(
    tmp_path: Path, tiny_result: Path
) -> None:
    folder = old_result(tmp_path, tiny_result, "plot.png")
    code, stdout, stderr = interrupt_after_incumbent(tmp_path, signal.SIGTERM, folder, "--force")
    assert code == 143, stdout + stderr
    assert_interrupted_plan(folder, stderr, "SIGTERM")  # also: the old plot.png is gone


class SigintAtMipStart(HighsBackend):
    """HiGHS that sends this process SIGINT from its own log callback as the MIP solve starts
    and holds HiGHS there until the handler has run (and asked HiGHS to stop)."""

    def run(self, model: Any, request: RunRequest) -> RunResult:
        guard, h = request.guard, self.highs
        assert guard is not None and h is not None

        def at_mip_start(event: Any) -> None:
            if "Solving MIP model" in event.message:
                os.kill(os.getpid(), signal.SIGINT)
                guard.wait()

        h.cbLogging.subscribe(at_mip_start)
        return super().run(model, request)


def test_sigint_before_an_incumbent_writes_nothing(tmp_path: Path, tiny_result: Path) -> None:
    """The signal arrives when HiGHS starts (``--start none``: no incumbent yet).

    It is sent from HiGHS's own log callback, which holds HiGHS until the handler has asked it
    to stop. Sent from our copy of the log instead (Pyomo passes it on late), HiGHS went on
    meanwhile and had found a plan on a loaded CI machine.
    """
    handler = signal.getsignal(signal.SIGINT)
    folder = old_result(tmp_path, tiny_result)
    before = snapshot(folder)
    small = mission(tmp_path, "small.yaml")
    with use_backend(SigintAtMipStart):
        result = invoke("solve", small, "-o", folder, "-q", "--start", "none", "--force")
    assert result.exit_code == 130, result.output
    assert "interrupted by SIGINT: no result written" in result.stderr
    no_traceback(result.output)
    assert snapshot(folder) == before  # the old result, untouched
    assert hidden(tmp_path) == []
    assert signal.getsignal(signal.SIGINT) is handler  # restored


def test_sigint_during_the_build_exits_130_without_output(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import uavdsl.assembly.builder as builder

    build = builder.build_model

    def interrupted_build(*args: Any, **kwargs: Any) -> Any:
        os.kill(os.getpid(), signal.SIGINT)  # the handler raises at the next bytecode
        return build(*args, **kwargs)

    monkeypatch.setattr(builder, "build_model", interrupted_build)
    result = invoke("solve", mission(tmp_path), "-o", tmp_path / "out", "-q")
    assert result.exit_code == 130, result.output
    assert result.stderr.strip() == "interrupted by SIGINT: no result written"
    assert not (tmp_path / "out").exists()
    assert hidden(tmp_path) == []


def test_sigterm_during_the_start_heuristic_exits_143_and_keeps_the_old_result(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, tiny_result: Path
) -> None:
    import uavdsl.solver.start as start

    route_start = start.route_start

    def interrupted_start(*args: Any, **kwargs: Any) -> Any:
        os.kill(os.getpid(), signal.SIGTERM)
        return route_start(*args, **kwargs)

    monkeypatch.setattr(start, "route_start", interrupted_start)
    handler = signal.getsignal(signal.SIGTERM)
    folder = old_result(tmp_path, tiny_result)
    before = snapshot(folder)
    result = invoke("solve", mission(tmp_path), "-o", folder, "-q", "--force")
    assert result.exit_code == 143, result.output
    assert "interrupted by SIGTERM: no result written" in result.stderr
    no_traceback(result.output)
    assert snapshot(folder) == before
    assert hidden(tmp_path) == []
    assert signal.getsignal(signal.SIGTERM) is handler


def test_interrupt_guard_raises_outside_a_solve_and_defers_inside() -> None:
    """``signal.raise_signal`` runs the handler before it returns (main thread)."""
    assert current_guard() is None
    with InterruptGuard() as guard:
        assert current_guard() is guard
        with pytest.raises(Interrupted) as info:
            signal.raise_signal(signal.SIGTERM)
        assert info.value.signum == signal.SIGTERM
        assert guard.wait(0)
        with guard.deferred():
            signal.raise_signal(signal.SIGINT)  # recorded only: nothing raised
        assert guard.signum == signal.SIGTERM  # the first signal counts
        with pytest.raises(Interrupted):
            guard.check()
    assert current_guard() is None


def test_guards_nest_and_restore_the_outer_one() -> None:
    with InterruptGuard() as outer:
        with InterruptGuard() as inner:
            assert current_guard() is inner
            with inner.deferred():
                signal.raise_signal(signal.SIGINT)
        assert current_guard() is outer
        assert (inner.signum, outer.signum) == (signal.SIGINT, None)
    assert current_guard() is None


ROUTED = RunResult(Termination.OTHER, "unknown", True, 3.0, 4.0)


def test_a_signal_during_a_run_stops_it_and_keeps_its_plan() -> None:
    """The backend is asked to stop (no exception in the run), its incumbent is the result;
    the next solve does not start."""

    def signal_mid_run(fake: FakeBackend, request: RunRequest) -> None:
        signal.raise_signal(signal.SIGTERM)
        assert fake.interrupts == 1  # the handler asked the running backend to stop

    fake = FakeBackend(ROUTED, on_run=signal_mid_run)
    with InterruptGuard() as guard:
        outcome = solve_model(object(), SolveSettings(), solver=fake)
        assert [r.guard for r in fake.requests] == [guard]
        assert guard.signum == signal.SIGTERM
        assert outcome.interrupted
        assert (outcome.status, outcome.termination) == ("feasible", "interrupted")
        assert (outcome.objective, outcome.bound) == (3.0, 4.0)
        assert fake.solutions_loaded == 1
        with pytest.raises(Interrupted):
            solve_model(object(), SolveSettings(), solver=FakeBackend(ROUTED))


def test_a_signal_before_the_run_keeps_it_from_starting() -> None:
    """A signal while the model is handed over (deferred) stops the solve before it runs."""
    ran: list[RunRequest] = []

    class SignalWhileLoading(FakeBackend):
        def load(self, model: Any) -> None:
            super().load(model)
            signal.raise_signal(signal.SIGINT)

    fake = SignalWhileLoading(ROUTED, on_run=lambda _, request: ran.append(request))
    with InterruptGuard() as guard, pytest.raises(Interrupted):
        solve_model(object(), SolveSettings(), solver=fake)
    assert guard.signum == signal.SIGINT
    assert ran == [] and fake.solutions_loaded == 0


def test_an_explicit_guard_reaches_the_backend() -> None:
    fake = FakeBackend(ROUTED)
    guard = InterruptGuard()  # not entered: no handlers, not the one in force
    solve_model(object(), SolveSettings(), solver=fake, guard=guard)
    assert [r.guard for r in fake.requests] == [guard]


# --- 2. a re-solve replaces the old result only when complete --------------------------------


def test_force_resolve_leaves_no_stale_file(tmp_path: Path, tiny_result: Path) -> None:
    folder = old_result(tmp_path, tiny_result, "plot.png")
    (folder / "solver.log").write_text("old log\n")
    result = invoke("solve", mission(tmp_path, "small.yaml"), "-o", folder, "-q", "--force")
    assert result.exit_code == EXIT_OK, result.output
    assert {p.name for p in folder.iterdir()} == OUTPUT_FILES  # plot.png of the old run gone
    assert read_json(folder)["mission_name"] == "cli-small"
    assert "old log" not in (folder / "solver.log").read_text(encoding="utf-8")
    assert hidden(tmp_path) == []


def test_force_resolve_keeps_files_that_are_not_results(tmp_path: Path, tiny_result: Path) -> None:
    folder = old_result(tmp_path, tiny_result, "plot.png", "notes.txt")
    result = invoke("solve", mission(tmp_path, "small.yaml"), "-o", folder, "-q", "--force")
    assert result.exit_code == EXIT_OK, result.output
    assert {p.name for p in folder.iterdir()} == OUTPUT_FILES | {"notes.txt"}
    assert (folder / "notes.txt").read_bytes() == b"old notes.txt"
    assert read_json(folder)["mission_name"] == "cli-small"
    assert hidden(tmp_path) == []


def test_failed_resolve_leaves_the_old_result_intact(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, tiny_result: Path
) -> None:
    """The solver crashes after HiGHS ran (and its live log was written)."""
    import uavdsl.solver.lexicographic as lexicographic
    import uavdsl.solver.start as start
    from uavdsl.solver.highs import solve_model

    def crashing_solve(*args: Any, **kwargs: Any) -> Any:
        outcome = solve_model(*args, **kwargs)
        if len(args) > 2 and args[2] is not None:  # the main solve, with the live log
            raise RuntimeError("solver crashed")
        return outcome

    monkeypatch.setattr(start, "solve_model", crashing_solve)
    monkeypatch.setattr(lexicographic, "solve_model", crashing_solve)  # the main solve's home
    folder = old_result(tmp_path, tiny_result, "plot.png")
    before = snapshot(folder)
    result = invoke(
        "solve", mission(tmp_path, "small.yaml"), "-o", folder, "-q", "--force", check=False
    )
    assert result.exit_code == 1, result.output
    assert "internal error: RuntimeError: solver crashed" in result.stderr
    assert snapshot(folder) == before
    assert hidden(tmp_path) == []


# --- 3. no file through a symbolic link, no two solves in one folder -------------------------


def test_dangling_solver_log_link_is_refused(tmp_path: Path) -> None:
    folder = tmp_path / "out"
    folder.mkdir()
    outside = tmp_path / "outside.txt"
    (folder / "solver.log").symlink_to(outside)
    result = invoke("solve", mission(tmp_path), "-o", folder, "-q")
    assert result.exit_code == EXIT_INVALID, result.output
    assert f"{folder / 'solver.log'} is a symbolic link" in result.stderr
    assert not outside.exists()
    assert [p.name for p in folder.iterdir()] == ["solver.log"]


@pytest.mark.parametrize("name", ["solution.json", "trajectory.csv", "solver.log", "plot.png"])
def test_linked_result_files_are_refused_even_with_force(
    tmp_path: Path, tiny_result: Path, name: str
) -> None:
    folder = old_result(tmp_path, tiny_result)
    victim = tmp_path / "victim"
    victim.write_text("keep me")
    (folder / name).unlink(missing_ok=True)
    (folder / name).symlink_to(victim)
    result = invoke("solve", mission(tmp_path), "-o", folder, "-q", "--force")
    assert result.exit_code == EXIT_INVALID, result.output
    assert "is a symbolic link; refusing to write through it" in result.stderr
    assert victim.read_text() == "keep me"
    assert (folder / name).is_symlink()


def test_linked_output_folder_is_refused(tmp_path: Path) -> None:
    real = tmp_path / "real"
    real.mkdir()
    (tmp_path / "link").symlink_to(real)
    result = invoke("solve", mission(tmp_path), "-o", tmp_path / "link", "-q")
    assert result.exit_code == EXIT_INVALID, result.output
    assert f"{tmp_path / 'link'} is a symbolic link" in result.stderr
    assert list(real.iterdir()) == []


def test_plot_refuses_a_linked_target_and_writes_atomically(
    tmp_path: Path, tiny_result: Path
) -> None:
    pytest.importorskip("matplotlib")
    folder = old_result(tmp_path, tiny_result)
    victim = tmp_path / "victim.png"
    victim.write_bytes(b"keep me")
    (folder / "plot.png").symlink_to(victim)
    result = invoke("plot", folder, "--force")
    assert result.exit_code == EXIT_INVALID, result.output
    assert "is a symbolic link" in result.stderr
    assert victim.read_bytes() == b"keep me"
    (folder / "plot.png").unlink()
    result = invoke("plot", folder)
    assert result.exit_code == EXIT_OK, result.output
    assert (folder / "plot.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert hidden(folder) == []


def test_export_refuses_a_linked_target(tmp_path: Path) -> None:
    victim = tmp_path / "victim.lp"
    victim.write_text("keep me")
    link = tmp_path / "model.lp"
    link.symlink_to(victim)
    result = invoke("export", mission(tmp_path), "-o", link, "--force")
    assert result.exit_code == EXIT_INVALID, result.output
    assert f"{link} is a symbolic link" in result.stderr
    assert victim.read_text() == "keep me"
    (tmp_path / "dangling.mps").symlink_to(tmp_path / "nowhere.mps")
    result = invoke("export", mission(tmp_path), "-o", tmp_path / "dangling.mps")
    assert result.exit_code == EXIT_INVALID, result.output
    assert not (tmp_path / "nowhere.mps").exists()


def test_second_solve_into_a_folder_being_written_exits_2(tmp_path: Path) -> None:
    folder = tmp_path / "out"
    fd = os.open(tmp_path / ".out.lock", os.O_RDWR | os.O_CREAT)  # as a running solve holds it
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        result = invoke("solve", mission(tmp_path), "-o", folder, "-q")
    finally:
        os.close(fd)
    assert result.exit_code == EXIT_INVALID, result.output
    assert f"{folder} is being written by another uavdsl solve" in result.stderr
    assert not folder.exists()
    result = invoke("solve", mission(tmp_path), "-o", folder, "-q")  # free again
    assert result.exit_code == EXIT_OK, result.output
    assert hidden(tmp_path) == []  # the lock file is removed at the end


def test_output_folder_lock_is_exclusive_and_released(tmp_path: Path) -> None:
    target = tmp_path / "out"
    with (
        OutputFolder(target, force=False),
        pytest.raises(OutputLockedError, match="being written by another"),
    ):
        OutputFolder(target, force=False).__enter__()
    with OutputFolder(target, force=False) as again:
        assert again.target == target
    assert list(tmp_path.iterdir()) == []


def test_default_folder_skips_a_name_another_solve_is_writing(tmp_path: Path) -> None:
    (tmp_path / ".cli-tiny.lock").touch()
    assert files.default_output_dir("cli-tiny", tmp_path) == tmp_path / "cli-tiny-2"
    (tmp_path / "cli-tiny-2").symlink_to(tmp_path / "nowhere")
    assert files.default_output_dir("cli-tiny", tmp_path) == tmp_path / "cli-tiny-3"


# --- 4. a full disk or an unwritable folder --------------------------------------------------


def fail_writes_under(
    monkeypatch: pytest.MonkeyPatch, directory: Path, code: int = errno.ENOSPC
) -> None:
    """``os.write`` to any file under ``directory`` fails with ``code``."""
    write = os.write

    def failing(fd: int, data: Any) -> int:
        try:
            where = os.readlink(f"/proc/self/fd/{fd}")
        except OSError:
            where = ""
        if where.startswith(str(directory)):
            raise OSError(code, os.strerror(code))
        return write(fd, data)

    monkeypatch.setattr(os, "write", failing)


@pytest.mark.skipif(not Path("/proc/self/fd").is_dir(), reason="needs /proc/self/fd")
def test_full_disk_exits_2_with_the_summary(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    fail_writes_under(monkeypatch, tmp_path)
    folder = tmp_path / "out"
    result = invoke("solve", mission(tmp_path), "-o", folder, "-q")
    assert result.exit_code == EXIT_INVALID, result.output
    assert f"error: cannot write {folder / 'solution.json'}: {ENOSPC_MESSAGE}" in result.stderr
    assert "cli-tiny: optimal" in result.stdout  # the solve is not lost
    assert re.search(r"objective 1\.0\d+", result.stdout), result.stdout
    assert "outputs NOT written" in result.stdout
    no_traceback(result.output)
    assert not folder.exists()
    assert hidden(tmp_path) == []


@pytest.mark.skipif(not Path("/proc/self/fd").is_dir(), reason="needs /proc/self/fd")
def test_full_disk_during_a_forced_resolve_keeps_the_old_result(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, tiny_result: Path
) -> None:
    folder = old_result(tmp_path, tiny_result, "plot.png")
    before = snapshot(folder)
    fail_writes_under(monkeypatch, tmp_path)
    result = invoke("solve", mission(tmp_path, "small.yaml"), "-o", folder, "-q", "--force")
    assert result.exit_code == EXIT_INVALID, result.output
    assert ENOSPC_MESSAGE in result.stderr
    assert "cli-small: optimal" in result.stdout
    assert snapshot(folder) == before
    assert hidden(tmp_path) == []


def test_log_stream_survives_a_full_disk(tmp_path: Path) -> None:
    stream = LogStream(tmp_path / "solver.log", None)

    class FullDisk:
        def write(self, s: str) -> int:
            raise OSError(errno.ENOSPC, ENOSPC_MESSAGE)

        def close(self) -> None:
            raise OSError(errno.ENOSPC, ENOSPC_MESSAGE)

    stream.file = FullDisk()  # type: ignore[assignment]
    assert stream.write("first line\n") == len("first line\n")
    assert stream.write("second line\n") == len("second line\n")
    assert stream.getvalue() == "first line\nsecond line\n"  # the whole log is kept in memory
    assert stream.error is not None and stream.error.errno == errno.ENOSPC
    stream.close()


@pytest.mark.skipif(os.geteuid() == 0, reason="root ignores folder permissions")
def test_read_only_folder_exits_2(tmp_path: Path) -> None:
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    try:
        result = invoke("solve", mission(tmp_path), "-o", ro / "out", "-q")
    finally:
        ro.chmod(0o755)
    assert result.exit_code == EXIT_INVALID, result.output
    assert f"cannot write {ro / 'out'}: Permission denied" in result.stderr
    assert list(ro.iterdir()) == []


@pytest.mark.parametrize("call", ["open", "mkdir"])
def test_unwritable_folder_exits_2_before_solving(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, call: str
) -> None:
    """As a read-only folder behaves, also for root: creating anything in it fails."""
    ro = tmp_path / "ro"
    ro.mkdir()
    real = getattr(os, call)

    def refused(path: Any, *args: Any, **kwargs: Any) -> Any:
        if str(path).startswith(str(ro)):
            raise PermissionError(errno.EACCES, os.strerror(errno.EACCES), str(path))
        return real(path, *args, **kwargs)

    monkeypatch.setattr(os, call, refused)
    result = invoke("solve", mission(tmp_path), "-o", ro / "out", "-q")
    assert result.exit_code == EXIT_INVALID, result.output
    assert f"cannot write {ro / 'out'}: Permission denied" in result.stderr
    assert "cli-tiny:" not in result.stdout  # refused before solving
    no_traceback(result.output)
    assert list(ro.iterdir()) == []


# --- 5. a point that breaks the rows is never "optimal" --------------------------------------


class ShiftedPositions(HighsBackend):
    """HiGHS whose loaded point has every x position 30 km off, as a loader bug might do it."""

    def load_solution(self, model: Any) -> None:
        super().load_solution(model)
        core = getattr(model, "core", None)  # the main model, not the route master's
        if core is not None:
            for v in core.x.values():
                if v.value is not None and not v.fixed:
                    v.set_value(v.value + 30.0, skip_validation=True)


def test_solution_that_breaks_the_rows_is_an_error(tmp_path: Path) -> None:
    folder = tmp_path / "out"
    with use_backend(ShiftedPositions):
        result = invoke("solve", mission(tmp_path), "-o", folder, "-q", "--start", "none")
    assert result.exit_code == EXIT_SOLVER_ERROR, result.output
    sol = read_json(folder)
    assert sol["status"] == "error"
    match = re.fullmatch(
        r"convergenceCriteriaSatisfied; the returned point violates (.+) by (\S+) \(relative\)",
        sol["termination"],
    )
    assert match, sol["termination"]
    assert "core." in match.group(1)
    assert float(match.group(2)) > 1e-3
    assert sol["objective"] is None and sol["gap"] is None and sol["uavs"] == []


def test_max_violation_of_a_hand_made_point() -> None:
    import pyomo.environ as pyo

    m = pyo.ConcreteModel()
    m.x = pyo.Var(bounds=(0, 10))
    m.y = pyo.Var(domain=pyo.Binary)
    m.c = pyo.Constraint(expr=m.x + 100 * m.y <= 50)
    m.obj = pyo.Objective(expr=m.x + m.y, sense=pyo.maximize)
    backend = HighsBackend()
    assert backend.max_violation(m) is None  # nothing loaded
    backend.load(m)
    assert backend.run(m, RunRequest(rel_gap=0.0)).has_solution
    backend.load_solution(m)
    assert (m.x.value, m.y.value) == pytest.approx((10.0, 0.0))

    def worst() -> tuple[float, str]:
        found = backend.max_violation(m)
        assert found is not None
        return found

    assert worst()[0] <= 1e-12
    m.y.set_value(1)  # row: 10 + 100 = 110 > 50, by 60 relative to its largest term 100
    value, where = worst()
    assert value == pytest.approx(0.6)
    assert where == "row c"
    m.y.set_value(0)
    m.x.set_value(12.0)  # bound 10, by 2 relative to the bound
    value, where = worst()
    assert value == pytest.approx(0.2)
    assert where == "the bounds of x"
    m.x.set_value(1.0)
    m.y.set_value(0.25)
    value, where = worst()
    assert value == pytest.approx(0.25)
    assert where == "the integrality of y"


# --- 6. --threads is bounded by the cores ----------------------------------------------------


@pytest.mark.parametrize("extra", [1, 100000])
def test_threads_above_the_cores_exit_2(tmp_path: Path, extra: int) -> None:
    cores = available_cores()
    threads = cores + extra
    result = invoke(
        "solve", mission(tmp_path), "-o", tmp_path / "out", "-q", "--threads", str(threads)
    )
    assert result.exit_code == EXIT_INVALID, result.output
    assert f"--threads must be >= 1 and <= {cores}" in result.stderr
    assert f"got {threads}" in result.stderr
    assert not (tmp_path / "out").exists()


def test_available_cores_is_the_affinity() -> None:
    expected = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    assert available_cores() == expected


# --- 7. every input or I/O problem is exit 2 -------------------------------------------------


def bad_solution_files(tmp_path: Path, tiny_result: Path) -> dict[str, tuple[Path, str]]:
    """Name → (path, expected message)."""
    text = (tiny_result / "solution.json").read_text(encoding="utf-8")
    cases = {
        "empty": ("", "is empty"),
        "garbage": ("\x00\x01garbage", "not valid JSON"),
        "truncated": (text[: len(text) // 2], "not valid JSON"),
        "yaml": ((DATA / "tiny.yaml").read_text(encoding="utf-8"), "not valid JSON"),
        "json-list": ("[1, 2, 3]", "not a uavdsl solution"),
        "json-object": ('{"status": "optimal"}', "not a uavdsl solution"),
    }
    out = {}
    for name, (content, message) in cases.items():
        path = tmp_path / f"{name}.json"
        path.write_text(content, encoding="utf-8")
        out[name] = (path, message)
    out["missing"] = (tmp_path / "missing.json", "no such file")
    (tmp_path / "empty-folder").mkdir()
    out["folder"] = (tmp_path / "empty-folder", "holds no solution.json")
    return out


@pytest.mark.parametrize(
    "case",
    ["empty", "garbage", "truncated", "yaml", "json-list", "json-object", "missing", "folder"],
)
@pytest.mark.parametrize("command", ["verify", "plot"])
def test_bad_solution_input_exits_2(
    tmp_path: Path, tiny_result: Path, case: str, command: str
) -> None:
    if command == "plot":
        pytest.importorskip("matplotlib")
    path, message = bad_solution_files(tmp_path, tiny_result)[case]
    result = invoke(command, path)
    assert result.exit_code == EXIT_INVALID, result.output
    assert result.stderr.startswith("error: "), result.stderr
    assert str(path) in result.stderr
    assert message in result.stderr
    no_traceback(result.output)


def test_verify_of_a_good_solution_still_works(tiny_result: Path) -> None:
    result = invoke("verify", tiny_result, "--mission", DATA / "tiny.yaml")
    assert result.exit_code == EXIT_OK, result.output


def closed_pipe_run(*args: str | Path, stream: str = "stdout") -> subprocess.CompletedProcess[str]:
    """Run the CLI with ``stream`` a pipe nobody reads (``| head -1`` after head exited)."""
    read, write = os.pipe()
    os.close(read)
    stdout, stderr = (write, subprocess.PIPE) if stream == "stdout" else (subprocess.PIPE, write)
    try:
        return subprocess.run(
            cli_command(*args),
            stdout=stdout,
            stderr=stderr,
            text=True,
            timeout=120,
            check=False,
        )
    finally:
        os.close(write)


@pytest.mark.parametrize("command", ["plugins", "verify"])
def test_broken_pipe_on_stdout_exits_2(tiny_result: Path, command: str) -> None:
    proc = closed_pipe_run(command, *([tiny_result] if command == "verify" else []))
    assert proc.returncode == EXIT_INVALID, proc.stderr
    assert "Exception ignored" not in proc.stderr
    no_traceback(proc.stderr)


def test_closed_stderr_does_not_lose_the_solve(tmp_path: Path) -> None:
    """The progress display stops (``solve … 2>&1 | head -1``); the solve and its files stay."""
    folder = tmp_path / "out"
    proc = closed_pipe_run("solve", mission(tmp_path, "small.yaml"), "-o", folder, stream="stderr")
    assert proc.returncode == EXIT_OK, proc.stdout
    assert "cli-small: optimal" in proc.stdout
    assert {p.name for p in folder.iterdir()} == OUTPUT_FILES
    assert read_json(folder)["status"] == "optimal"


# --- 8. verify / plot read only regular files of bounded size --------------------------------


@pytest.mark.parametrize("kind", ["device", "fifo"])
def test_verify_refuses_devices_and_fifos(tmp_path: Path, kind: str) -> None:
    if kind == "device":
        path = Path("/dev/zero")
    else:
        path = tmp_path / "pipe.json"
        os.mkfifo(path)  # no writer: a blocking open would hang
    proc = subprocess.run(
        cli_command("verify", path), capture_output=True, text=True, timeout=60, check=False
    )
    assert proc.returncode == EXIT_INVALID, proc.stderr
    assert f"error: {path} is not a regular file" in proc.stderr


def test_verify_refuses_more_than_the_cap(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, tiny_result: Path
) -> None:
    monkeypatch.setattr(files, "MAX_SOLUTION_BYTES", 1000)
    size = (tiny_result / "solution.json").stat().st_size
    assert size > 1000
    for command in ("verify", "plot"):
        result = invoke(command, tiny_result)
        assert result.exit_code == EXIT_INVALID, result.output
        assert "is larger than 1000 bytes" in result.stderr


def test_mission_gives_a_tighter_cap(tmp_path: Path, tiny_result: Path) -> None:
    """Whitespace keeps the JSON valid: 3 MB pass the hard cap but not the tiny mission's."""
    padded = tmp_path / "padded.json"
    text = (tiny_result / "solution.json").read_text(encoding="utf-8")
    padded.write_text(text + " " * 3_000_000, encoding="utf-8")
    assert invoke("verify", padded).exit_code == EXIT_OK
    result = invoke("verify", padded, "--mission", DATA / "tiny.yaml")
    assert result.exit_code == EXIT_INVALID, result.output
    assert re.search(r"is larger than \d+ bytes", result.stderr), result.stderr
    cap = int(re.findall(r"larger than (\d+) bytes", result.stderr)[0])
    assert 1_000_000 < cap < 3_000_000


def test_read_bounded_reads_at_most_the_cap_plus_one(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    big = tmp_path / "big.json"
    with big.open("wb") as fh:
        fh.truncate(50 * 2**20)  # sparse: 50 MB of zeros, no disk used
    read = os.read
    total = 0

    def counting(fd: int, n: int) -> bytes:
        nonlocal total
        data = read(fd, n)
        total += len(data)
        return data

    monkeypatch.setattr(os, "read", counting)
    with pytest.raises(files.SolutionReadError, match="larger than 1048576 bytes"):
        read_bounded(big, 2**20)
    assert total <= 2**20 + 1
    small = tmp_path / "small.json"
    small.write_bytes(b"{}")
    assert read_bounded(small, 2**20) == b"{}"
