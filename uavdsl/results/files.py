"""Output folders: solution.json, trajectory.csv, solver.log; never silently replaced.

A solve writes into a fresh hidden staging folder next to the target and moves the complete
result into place only at the end (:class:`OutputFolder`), under an exclusive lock, so an
interrupted, failed or concurrent run never leaves half a result or mixes two. Every file is
written by temporary file + rename, and nothing is written through a symbolic link.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import json
import os
import shutil
import tempfile
from collections.abc import Iterator, Sequence
from pathlib import Path
from types import TracebackType

from pydantic import ValidationError

from uavdsl.results.solution import Solution

# the table is defined in uavdsl.results.table; its writer's names stay importable from here
from uavdsl.results.table import TrajectoryRow as TrajectoryRow
from uavdsl.results.table import trajectory_csv as trajectory_csv
from uavdsl.results.table import trajectory_header as trajectory_header
from uavdsl.results.table import trajectory_rows as trajectory_rows
from uavdsl.safe_read import UnreadableFile, read_limited, read_text_limited

OUTPUT_FILES = ("solution.json", "trajectory.csv", "solver.log")
#: Files of a result folder a re-solve replaces (``uavdsl plot`` adds plot.png).
RESULT_FILES = (*OUTPUT_FILES, "plot.png")
#: Hard cap on the bytes ``verify`` / ``plot`` read (a paper-sized solution is a few MB).
MAX_SOLUTION_BYTES = 256 * 2**20


class FilesError(Exception):
    """An expected input/output problem: the CLI prints it and exits 2."""


class OutputExistsError(FilesError):
    """The output location already holds results and ``--force`` was not given."""


class OutputLockedError(FilesError):
    """Another uavdsl process is writing into the same output folder."""


class OutputWriteError(FilesError):
    """A file could not be written (disk full, read-only folder, ...)."""


class SolutionReadError(FilesError):
    """A solution file is missing, not a regular file, too big or not a uavdsl solution."""


def _reason(exc: OSError) -> str:
    return os.strerror(exc.errno) if exc.errno else str(exc)


def cannot_write(path: Path, exc: OSError) -> OutputWriteError:
    """The user-facing error for a failed write of ``path``."""
    return OutputWriteError(f"cannot write {path}: {_reason(exc)}")


def refuse_symlink(path: Path) -> None:
    """Refuse to write ``path`` when it is a symbolic link (it could point anywhere)."""
    if path.is_symlink():
        raise OutputExistsError(f"{path} is a symbolic link; refusing to write through it")


def check_new_file(path: Path, force: bool) -> None:
    """Refuse a symbolic link, and an existing file unless ``force`` (single-file outputs)."""
    refuse_symlink(path)
    if os.path.lexists(path) and not force:
        raise OutputExistsError(f"{path} exists; pass --force to overwrite it")


def _lock_path(path: Path) -> Path:
    return path.parent / f".{path.name}.lock"


def default_output_dir(mission_name: str, base: Path | None = None) -> Path:
    """A new folder named after the mission: ``name``, or ``name-2``, ``name-3``, … if taken
    (by a file, a link or a run still writing it)."""
    base = base or Path.cwd()
    candidate = base / mission_name
    n = 2
    while os.path.lexists(candidate) or os.path.lexists(_lock_path(candidate)):
        candidate = base / f"{mission_name}-{n}"
        n += 1
    return candidate


def check_output_dir(path: Path, force: bool, extra: Sequence[str] = ()) -> None:
    """Refuse a ``path`` that is a link or a file, holds a link where a result goes, or already
    holds any of our outputs (or the ``extra`` files a command writes beside them), unless
    ``force``."""
    refuse_symlink(path)
    if os.path.lexists(path) and not path.is_dir():
        raise OutputExistsError(f"{path} exists and is not a folder")
    for f in (*RESULT_FILES, *extra):
        refuse_symlink(path / f)
    taken = [f for f in (*OUTPUT_FILES, *extra) if os.path.lexists(path / f)]
    if taken and not force:
        raise OutputExistsError(
            f"{path} already holds {', '.join(taken)}; "
            "choose another folder with -o or pass --force"
        )


def prepare_output_dir(path: Path, force: bool) -> None:
    """:func:`check_output_dir`, then create the folder."""
    check_output_dir(path, force)
    path.mkdir(parents=True, exist_ok=True)


class OutputFolder:
    """The output folder of one solve: lock, staging folder, replacement when complete.

    ``with OutputFolder(target, force) as out:`` checks ``target`` and takes an exclusive
    ``flock`` on ``.NAME.lock`` next to it (a second solve into the same folder fails with
    :class:`OutputLockedError`); :meth:`stage` creates the hidden staging folder
    ``.NAME.partial-XXXX`` next to the target; :meth:`commit` moves the complete result into
    place. Leaving the block removes the staging folder (an uncommitted, interrupted or failed
    run leaves the old result as it was) and the lock file.
    """

    def __init__(self, target: Path, force: bool, extra: Sequence[str] = ()) -> None:
        # "-o ." has no name to put a lock or staging folder beside: use the absolute path
        self.target = (
            target if target.name not in ("", ".", "..") else Path(os.path.abspath(target))
        )
        self.force = force
        self.extra = tuple(extra)
        """Files a command writes beside the result (:meth:`write_file`), e.g. a search record:
        guarded, replaced and removed like the result files."""
        self.staging: Path | None = None
        self._lock_fd: int | None = None

    def __enter__(self) -> OutputFolder:
        check_output_dir(self.target, self.force, self.extra)  # cheap refusals first
        try:
            self.target.parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise cannot_write(self.target, exc) from None
        self._lock_fd = _lock(self.target)
        try:
            check_output_dir(self.target, self.force, self.extra)  # a run may have finished
        except BaseException:
            self._unlock()
            raise
        return self

    def stage(self) -> Path:
        """Create the staging folder (mode as ``mkdir`` would make it) and return it."""
        try:
            tmp = tempfile.mkdtemp(dir=self.target.parent, prefix=f".{self.target.name}.partial-")
            os.chmod(tmp, 0o777 & ~_umask())
        except OSError as exc:
            raise cannot_write(self.target, exc) from None
        self.staging = Path(tmp)
        return self.staging

    def write(self, solution: Solution, log: str | None) -> None:
        """Write the result files into the staging folder; errors name the target's files."""
        assert self.staging is not None, "stage() first"
        for name, text in _output_texts(solution, log):
            try:
                write_text_atomic(self.staging / name, text)
            except OSError as exc:
                raise cannot_write(self.target / name, exc) from None

    def write_file(self, name: str, text: str) -> None:
        """Write one of the :attr:`extra` files into the staging folder."""
        assert self.staging is not None, "stage() first"
        assert name in self.extra, f"{name} is not one of this folder's extra files"
        try:
            write_text_atomic(self.staging / name, text)
        except OSError as exc:
            raise cannot_write(self.target / name, exc) from None

    def commit(self) -> None:
        """Replace the old result by the staged one.

        A new target or one that holds nothing but result files is swapped as a whole folder
        (no stale file of the old run survives); a folder that also holds other files keeps
        them, and only the result files are replaced (each by one rename) or removed.
        """
        assert self.staging is not None, "stage() first"
        target, staging = self.target, self.staging
        refuse_symlink(target)
        try:
            if not os.path.lexists(target):
                os.rename(staging, target)
            elif set(os.listdir(target)) <= {*RESULT_FILES, *self.extra}:
                old = Path(tempfile.mkdtemp(dir=target.parent, prefix=f".{target.name}.old-"))
                os.rename(target, old / "result")
                try:
                    os.rename(staging, target)
                except BaseException:
                    os.rename(old / "result", target)
                    raise
                shutil.rmtree(old, ignore_errors=True)
            else:
                _replace_files(staging, target, self.extra)
        except OSError as exc:
            raise cannot_write(target, exc) from None
        self.staging = None

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if self.staging is not None:
            shutil.rmtree(self.staging, ignore_errors=True)
            self.staging = None
        self._unlock()

    def _unlock(self) -> None:
        if self._lock_fd is not None:
            # unlink while still holding the lock: a waiter that opened the old file notices
            # (see _lock) instead of sharing the folder with the next run
            with contextlib.suppress(OSError):
                os.unlink(_lock_path(self.target))
            os.close(self._lock_fd)
            self._lock_fd = None


def _lock(target: Path) -> int:
    """An exclusive ``flock`` on ``.NAME.lock`` next to ``target``; the open descriptor."""
    path = _lock_path(target)
    while True:
        try:
            fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW | os.O_CLOEXEC, 0o666)
        except OSError as exc:
            if exc.errno == errno.ELOOP:
                raise OutputExistsError(f"{path} is a symbolic link; refusing to use it") from None
            raise cannot_write(target, exc) from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            raise OutputLockedError(
                f"{target} is being written by another uavdsl solve (lock {path}); "
                "wait for it to finish or choose another folder with -o"
            ) from None
        except OSError as exc:
            os.close(fd)
            raise cannot_write(target, exc) from None
        try:  # the previous holder may have removed the file after we opened it
            if os.path.samestat(os.fstat(fd), os.stat(path, follow_symlinks=False)):
                return fd
        except FileNotFoundError:
            pass
        os.close(fd)


def _replace_files(staging: Path, target: Path, extra: Sequence[str] = ()) -> None:
    """Move every staged file into ``target`` and drop the old result files it did not make,
    through directory descriptors opened without following links."""
    flags = os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW | os.O_CLOEXEC
    src, dst = os.open(staging, flags), None
    try:
        dst = os.open(target, flags)
        new = os.listdir(src)
        for name in new:
            os.replace(name, name, src_dir_fd=src, dst_dir_fd=dst)
        for name in {*RESULT_FILES, *extra} - set(new):
            with contextlib.suppress(FileNotFoundError):
                os.unlink(name, dir_fd=dst)
    finally:
        os.close(src)
        if dst is not None:
            os.close(dst)
    os.rmdir(staging)


@contextlib.contextmanager
def atomic_file(path: Path) -> Iterator[Path]:
    """The one write-and-rename of uavdsl, for a writer that needs a file name (Pyomo's
    ``model.write``, say): a new, empty temporary file in ``path``'s folder to write into. When
    the block ends without an error the file is flushed to disk (``fsync``), given the usual
    permissions and renamed over ``path``, so a crash never leaves half a file; on an error it
    is removed and ``path`` stays as it was. A symbolic link at ``path`` is refused
    (:class:`OutputExistsError`), never followed."""
    refuse_symlink(path)
    fd, name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    tmp = Path(name)
    try:
        yield tmp
        fd = os.open(tmp, os.O_RDONLY | os.O_NOFOLLOW | os.O_CLOEXEC)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; results are ordinary files
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_bytes_atomic(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through :func:`atomic_file`: a crash never leaves half a
    file, and a link at ``path`` is never followed (it is refused)."""
    with atomic_file(path) as tmp:
        fd = os.open(tmp, os.O_WRONLY | os.O_NOFOLLOW | os.O_CLOEXEC)
        try:
            view = memoryview(data)
            while view:  # os.write may write less than asked
                view = view[os.write(fd, view) :]
        finally:
            os.close(fd)


def write_text_atomic(path: Path, text: str) -> None:
    """:func:`write_bytes_atomic` of UTF-8 text."""
    write_bytes_atomic(path, text.encode("utf-8"))


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def solution_json(solution: Solution) -> str:
    return json.dumps(solution.model_dump(mode="json"), indent=1, allow_nan=False) + "\n"


def _output_texts(solution: Solution, log: str | None) -> list[tuple[str, str]]:
    files = [
        ("solution.json", solution_json(solution)),
        ("trajectory.csv", trajectory_csv(solution)),
    ]
    if log is not None:
        files.append(("solver.log", log))
    return files


def write_outputs(path: Path, solution: Solution, log: str | None) -> list[Path]:
    """Write the output files into ``path`` (already prepared); ``log=None``: solver.log was
    written live during the solve."""
    out = []
    for name, text in _output_texts(solution, log):
        write_text_atomic(path / name, text)
        out.append(path / name)
    return out


def solution_size_cap(n_uavs: int, fine_points: int, mission_json_bytes: int) -> int:
    """Most bytes a ``solution.json`` of such a mission can reasonably hold.

    Per UAV and fine time point at most 64 series (12 core ones, the rest plugins') of at most
    40 bytes each as :func:`solution_json` writes them (real files use an eighth of that), the
    embedded normalised mission twice over, plus 1 MB for everything else; never more than
    :data:`MAX_SOLUTION_BYTES`.
    """
    estimate = 2**20 + n_uavs * fine_points * 64 * 40 + 2 * mission_json_bytes
    return min(MAX_SOLUTION_BYTES, estimate)


def read_bounded(path: Path, limit: int, what: str = "a solution of this size") -> bytes:
    """The bytes of the regular file ``path``, refusing FIFOs, devices and files over ``limit``
    (:func:`uavdsl.safe_read.read_limited`)."""
    try:
        return read_limited(path, limit, what)
    except UnreadableFile as exc:
        raise read_error(path, exc) from None


def read_bounded_text(path: Path, limit: int, what: str) -> str:
    """:func:`read_bounded` as UTF-8 text (a result folder's table, say)."""
    try:
        return read_text_limited(path, limit, what)
    except UnreadableFile as exc:
        raise read_error(path, exc) from None


def read_error(path: Path, exc: UnreadableFile) -> SolutionReadError:
    """The message of a result file that cannot be read, naming the file."""
    if exc.kind == "missing":
        return SolutionReadError(f"{path}: no such file")
    if exc.kind == "special":
        return SolutionReadError(f"{path} is not a regular file ({exc.reason})")
    if exc.kind == "too-large":
        return SolutionReadError(f"{path} is {exc.reason}")
    return SolutionReadError(f"cannot read {path}: {exc.reason}")


def read_solution(path: Path, max_bytes: int | None = None) -> Solution:
    """Load ``solution.json`` (or the folder holding it), reading at most ``max_bytes``
    (default :data:`MAX_SOLUTION_BYTES`)."""
    p = path / "solution.json" if path.is_dir() else path
    if path.is_dir() and not os.path.lexists(p):
        raise SolutionReadError(f"{path} holds no solution.json")
    data = read_bounded(p, MAX_SOLUTION_BYTES if max_bytes is None else max_bytes)
    if not data.strip():
        raise SolutionReadError(f"{p} is empty")
    try:
        return Solution.model_validate_json(data)
    except ValidationError as exc:
        first = exc.errors()[0]
        if first["type"] == "json_invalid":
            why = f"not valid JSON ({first['msg'].removeprefix('Invalid JSON: ')})"
        else:
            where = ".".join(str(x) for x in first["loc"]) or "top level"
            why = f"not a uavdsl solution ({exc.error_count()} problem(s); {where}: {first['msg']})"
        raise SolutionReadError(f"{p}: {why}") from None


def write_generated(files: dict[Path, str], force: bool) -> list[tuple[Path, bool]]:
    """Write generated text files (schemas, reference pages): each atomically, an identical one
    left alone, and none at all when one would change an existing file without ``force`` (it
    may hold the user's edits). Returns ``(path, written)`` per file."""
    changed = [p for p, text in files.items() if not _same_text(p, text)]
    refused = [p for p in changed if os.path.lexists(p) and not force]
    if refused:
        names = ", ".join(str(p) for p in refused)
        raise OutputExistsError(f"{names} would change; pass --force to overwrite")
    for path in changed:
        path.parent.mkdir(parents=True, exist_ok=True)
        try:
            write_text_atomic(path, files[path])
        except OSError as exc:
            raise cannot_write(path, exc) from None
    return [(p, p in changed) for p in files]


def _same_text(path: Path, text: str) -> bool:
    try:
        return not path.is_symlink() and path.read_text(encoding="utf-8") == text
    except (OSError, UnicodeDecodeError):
        return False
