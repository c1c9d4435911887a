"""The one way uavdsl reads a file the user names: regular files only, bounded in size.

Missions, imported airspace files, solutions, trajectory tables, bench specs and their result
tables all come from the user, so each read must end, and end soon: a FIFO without a writer
would block for ever, ``/dev/zero`` or ``/dev/urandom`` never end and report a size of 0, and a
file larger than anything of its kind can hold would only cost memory. The file is opened
non-blocking (a FIFO swapped in after a check cannot block the open), checked to be a regular
file on the open descriptor, and read in chunks up to ``limit + 1`` bytes whatever size it
claims. A leaf module: it imports nothing of uavdsl.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

#: What a file that is not a regular one is, in the user's words.
_SPECIAL = (
    (stat.S_ISDIR, "a directory"),
    (stat.S_ISFIFO, "a named pipe (FIFO)"),
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISSOCK, "a socket"),
)

_CHUNK = 1 << 20


class UnreadableFile(ValueError):
    """A file that cannot or must not be read. ``reason`` says why without the path, so a
    caller can name the file as the user wrote it; ``str()`` is ``path: reason``."""

    def __init__(self, reason: str, kind: str = "unreadable", path: str | Path = "") -> None:
        super().__init__(f"{path}: {reason}" if str(path) else reason)
        self.reason = reason
        self.kind = kind
        """``missing``, ``special``, ``too-large``, ``permission`` or ``unreadable``."""
        self.path = str(path)


def kind_of(mode: int) -> str | None:
    """``None`` for a regular file, else what the file is (``a named pipe (FIFO)``, ...)."""
    if stat.S_ISREG(mode):
        return None
    return next((name for test, name in _SPECIAL if test(mode)), "not a regular file")


def read_limited(
    path: str | Path, limit: int, what: str = "a file", hint: str = "give a regular file"
) -> bytes:
    """The bytes of the regular file ``path``, at most ``limit`` of them.

    Raises :class:`UnreadableFile` for a missing file, a directory, FIFO, device or socket
    (``is a named pipe (FIFO), not {what}; {hint}``), a file of more than ``limit`` bytes and
    any other error of the operating system.
    """
    try:
        return _read(path, limit, what, hint)
    except UnreadableFile as exc:
        raise UnreadableFile(exc.reason, exc.kind, path) from None


def _read(path: str | Path, limit: int, what: str, hint: str) -> bytes:
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | os.O_CLOEXEC)
    except FileNotFoundError:
        raise UnreadableFile("no such file", "missing") from None
    except PermissionError:
        raise UnreadableFile("permission denied: cannot read the file", "permission") from None
    except IsADirectoryError:
        raise UnreadableFile(f"is a directory, not {what}", "special") from None
    except OSError as exc:
        raise UnreadableFile(f"cannot read the file: {_reason(exc)}") from None
    try:
        info = os.fstat(fd)
        special = kind_of(info.st_mode)
        if special is not None:
            raise UnreadableFile(f"is {special}, not {what}; {hint}", "special")
        if info.st_size > limit:
            raise UnreadableFile(_too_large(limit, what), "too-large")
        chunks: list[bytes] = []
        total = 0
        while total <= limit:  # the size may grow while we read: count what arrives
            chunk = os.read(fd, min(_CHUNK, limit + 1 - total))
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
    except IsADirectoryError:
        raise UnreadableFile(f"is a directory, not {what}", "special") from None
    except OSError as exc:
        raise UnreadableFile(f"cannot read the file: {_reason(exc)}") from None
    finally:
        os.close(fd)
    if total > limit:
        raise UnreadableFile(_too_large(limit, what), "too-large")
    return b"".join(chunks)


def read_text_limited(path: str | Path, limit: int, what: str = "a file") -> str:
    """:func:`read_limited` decoded as UTF-8 (a byte-order mark is dropped); bytes that are not
    UTF-8 are an :class:`UnreadableFile` naming the line."""
    raw = read_limited(path, limit, what)
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw.count(b"\n", 0, exc.start) + 1
        kind = "a binary file" if b"\0" in raw else "not UTF-8 text"
        raise UnreadableFile(
            f"line {line}: {kind}: byte 0x{raw[exc.start]:02x} cannot be decoded",
            "unreadable",
            path,
        ) from None


def _too_large(limit: int, what: str) -> str:
    return f"larger than {limit} bytes, more than {what} can reasonably hold"


def _reason(exc: OSError) -> str:
    return exc.strerror or str(exc)
