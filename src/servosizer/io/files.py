"""Safe output: a file is written whole or not at all, and nothing of the user's is ever lost.

- A file is written to a temporary sibling and renamed into place. A target that is not a regular
  file is never renamed over: a device or a FIFO (``-o /dev/stdout``) is written through, a
  directory is refused; a symbolic link is followed.
- An output directory is recognisable as ours by its marker file (``MARKER``). An existing
  directory without it, unless empty, is refused: nothing in it is deleted or moved.
- Temporary siblings carry the writing process's id (``.<name>.tmp-<pid>-…``); the next run removes
  those whose process is gone (a SIGKILL during the final write leaves nothing behind for long).
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import shutil
import signal
import stat
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import BinaryIO

from .errors import InputError

#: The file that marks a directory as servosizer's output (its content: what wrote it).
MARKER = ".servosizer-output"
_TEMPORARY = re.compile(r"^\.(?P<name>.+)\.(?:tmp|new|old)-(?P<pid>\d+)-")


class OutputError(InputError):
    """An output path that cannot be written without harm, or whose writing failed: named, nothing written."""

    def __init__(self, message: str) -> None:
        super().__init__(message, field="out")


class Terminated(BaseException):
    """SIGTERM, raised where the process is so that every cleanup runs (like KeyboardInterrupt)."""


#: The signal that asked this process to stop, if any: no output is renamed into place after it.
_stop_requested: list[int] = []


def request_stop(signum: int) -> None:
    """Note that a signal asked the process to stop (the SIGTERM handler calls this; see :func:`check_stop`)."""
    _stop_requested.append(signum)


def stop_requested() -> int | None:
    """The signal that asked the process to stop, or None."""
    return _stop_requested[0] if _stop_requested else None


def check_stop() -> None:
    """Raise :class:`Terminated` if a signal asked the process to stop: called at safe points (progress,
    chunks, before every final rename), since an exception raised inside the signal handler itself
    could land in a finaliser and be lost."""
    signum = stop_requested()
    if signum is not None:
        raise KeyboardInterrupt if signum == signal.SIGINT else Terminated


def _temporary_prefix(name: str, kind: str = "tmp") -> str:
    return f".{name}.{kind}-{os.getpid()}-"


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def remove_stale_temporaries(directory: Path, name: str | None = None) -> list[Path]:
    """Remove our temporary siblings (of ``name``, or of any file) whose writing process is gone."""
    removed = []
    if not directory.is_dir():
        return removed
    for entry in directory.iterdir():
        match = _TEMPORARY.match(entry.name)
        if match is None or (name is not None and match["name"] != name) or _alive(int(match["pid"])):
            continue
        if entry.is_dir() and not entry.is_symlink():
            shutil.rmtree(entry, ignore_errors=True)
        else:
            entry.unlink(missing_ok=True)
        removed.append(entry)
    return removed


def _resolved_file_target(path: str | Path) -> tuple[Path, bool]:
    """The path to write, and whether to write through it (a device, a FIFO, a socket)."""
    target = Path(path)
    if target.is_symlink():
        target = target.resolve()
    if not target.exists():
        return target, False
    mode = target.stat().st_mode
    if stat.S_ISDIR(mode):
        raise OutputError(f"{path}: is a directory; give a file name")
    if stat.S_ISREG(mode):
        return target, False
    return target, True  # character or block device, FIFO, socket: written through, never replaced


@contextlib.contextmanager
def atomic_output(path: str | Path) -> Iterator[BinaryIO]:
    """A binary handle whose content replaces ``path`` only when the block ends without an error."""
    target, through = _resolved_file_target(path)
    if through:
        with open(target, "wb") as handle:
            yield handle
        return
    directory = target.parent
    directory.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(directory, target.name)
    descriptor, temporary = tempfile.mkstemp(dir=directory, prefix=_temporary_prefix(target.name))
    try:
        with os.fdopen(descriptor, "wb") as handle:
            yield handle
        os.chmod(temporary, 0o644)
        check_stop()
        os.replace(temporary, target)
    except OSError as error:
        Path(temporary).unlink(missing_ok=True)
        raise OutputError(f"{path}: cannot write ({error.strerror or error}); nothing was written") from error
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def write_bytes_atomically(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path`` whole or not at all (see the module's docstring)."""
    with atomic_output(path) as handle:
        handle.write(data)


def write_text_atomically(path: str | Path, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` whole or not at all."""
    write_bytes_atomically(path, text.encode())


def check_output_file(path: str | Path, what: str = "output file") -> None:
    """Refuse, before any work, an output file that cannot be written: a directory, or a place not writable."""
    target, through = _resolved_file_target(path)
    if not through:
        _check_creatable(target, f"{what} {path}")


def check_output_directory(out_dir: str | Path, what: str = "output directory") -> Path:
    """Refuse, before any work, an output directory that is not ours or that cannot be written.

    Ours: absent, empty, or holding ``MARKER``. Returns the resolved path.
    """
    target = Path(out_dir).resolve()
    if target.exists() or target.is_symlink():
        if not target.is_dir():
            raise OutputError(f"{what} {out_dir}: exists and is not a directory; nothing was written")
        if not (target / MARKER).is_file() and any(target.iterdir()):
            raise OutputError(
                f"{what} {out_dir}: the directory exists and is not a servosizer output directory (it has no "
                f"{MARKER}); choose a new directory, or empty it yourself: nothing in it was changed"
            )
    _check_creatable(target, f"{what} {out_dir}")
    if target.exists() and not os.access(target, os.W_OK | os.X_OK):
        raise OutputError(f"{what} {out_dir}: not writable (permission denied); nothing was written")
    return target


def _check_creatable(target: Path, where: str) -> None:
    """Refuse a target whose nearest existing ancestor is not a writable directory."""
    probe = target.parent
    while not probe.exists():
        probe = probe.parent
    if not probe.is_dir():
        raise OutputError(f"{where}: {probe} is not a directory; nothing was written")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise OutputError(f"{where}: {probe} is not writable (permission denied); nothing was written")


def mark_output_directory(directory: Path, command: str) -> None:
    """Write the marker that makes ``directory`` recognisable as this program's output."""
    (directory / MARKER).write_text(json.dumps({"written_by": "servosizer", "command": command}) + "\n")


def write_directory_atomically(out_dir: str | Path, files: dict[str, bytes], command: str = "servosizer") -> Path:
    """Write ``files`` into a new directory, then swap it in for ``out_dir`` (ours or absent only)."""
    target = check_output_directory(out_dir)
    target.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(target.parent, target.name)
    staging = Path(tempfile.mkdtemp(dir=target.parent, prefix=_temporary_prefix(target.name, "new")))
    try:
        for relative, data in files.items():
            path = staging / relative
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(data)
        mark_output_directory(staging, command)
        staging.chmod(0o755)
        check_stop()
        if target.exists():
            retired = Path(tempfile.mkdtemp(dir=target.parent, prefix=_temporary_prefix(target.name, "old")))
            retired.rmdir()
            target.rename(retired)
            staging.rename(target)
            shutil.rmtree(retired, ignore_errors=True)
        else:
            staging.rename(target)
    except OSError as error:
        shutil.rmtree(staging, ignore_errors=True)
        raise OutputError(f"{out_dir}: cannot write ({error.strerror or error}); nothing was written") from error
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    return target
