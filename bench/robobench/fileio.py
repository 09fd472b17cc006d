# SPDX-License-Identifier: MIT
"""Writing results so that a reader never sees half a file, and a set of files that land together or not at all.

Every file goes to a temporary file beside it (``.NAME.PID.XXXX.tmp``), then is renamed over it. Inside
:func:`all_or_nothing` the renames wait for the end of the block: an exception (Ctrl-C among them) leaves every file
as it was, and the renames themselves run with Ctrl-C and SIGTERM held back. What the block wrote is read back
through :func:`read_bytes` and :func:`read_text`.
"""

from __future__ import annotations

import json
import os
import re
import tempfile
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

from robobench import interrupt

_UMASK = os.umask(0)
os.umask(_UMASK)
_LEFT = re.compile(r"^\..+\.(\d+)\.[^.]+\.tmp$")  # a temporary file of write_atomically: its writer's pid
_local = threading.local()  # .staged: path -> (temporary file, content) of the open all_or_nothing block


def _staged() -> dict[Path, tuple[str, bytes]] | None:
    return getattr(_local, "staged", None)


def write_atomically(path: Path, content: str | bytes) -> None:
    """Write ``content`` (text, or bytes as they are) to a temporary file beside ``path``, then rename it over
    ``path`` (at the end of the open :func:`all_or_nothing` block, if there is one in this thread)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    data = content if isinstance(content, bytes) else content.encode("utf-8")
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.{os.getpid()}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
        os.chmod(temporary, 0o666 & ~_UMASK)  # mkstemp makes 0600; the result is an ordinary file
        staged = _staged()
        if staged is None:
            os.replace(temporary, path)
            return
        key = Path(os.path.abspath(path))
        if key in staged:
            Path(staged[key][0]).unlink(missing_ok=True)
        staged[key] = (temporary, data)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


@contextmanager
def all_or_nothing() -> Iterator[None]:
    """The files written in the block are renamed into place at its end, together; on an exception none is."""
    if _staged() is not None:  # within a block already: its end commits these too
        yield
        return
    _local.staged = staged = {}
    try:
        yield
    except BaseException:
        _local.staged = None
        for temporary, _ in staged.values():
            Path(temporary).unlink(missing_ok=True)
        raise
    _local.staged = None
    with interrupt.deferred():
        for path, (temporary, _) in staged.items():
            os.replace(temporary, path)


def read_bytes(path: Path) -> bytes:
    """``path``'s content, as the open :func:`all_or_nothing` block wrote it if it did."""
    staged = _staged()
    key = Path(os.path.abspath(path))
    if staged is not None and key in staged:
        return staged[key][1]
    return path.read_bytes()


def read_text(path: Path) -> str:
    return read_bytes(path).decode("utf-8")


def exists(path: Path) -> bool:
    """Whether ``path`` is a file, or one the open :func:`all_or_nothing` block wrote."""
    staged = _staged()
    return path.is_file() or (staged is not None and Path(os.path.abspath(path)) in staged)


def remove_leftovers(directory: Path) -> None:
    """Remove the temporary files a killed writer left under ``directory`` (its pid no longer runs)."""
    if not directory.is_dir():
        return
    for path in directory.rglob(".*.tmp"):
        writer = _LEFT.match(path.name)
        if writer and not Path(f"/proc/{writer.group(1)}").exists():
            path.unlink(missing_ok=True)


def read_kept(path: Path) -> dict:
    """A JSON object robobench kept for itself (a build's records, a figure's stamp), or {} when it is absent or
    not one (cut short, edited): it is then made again, never trusted."""
    try:
        kept = json.loads(path.read_text())
    except (OSError, ValueError):
        return {}
    return kept if isinstance(kept, dict) else {}


def kept_or_made(path: Path, key: str, make: Callable[[], object]) -> tuple[object, bool]:
    """The JSON value kept at ``path`` for ``key`` and True; or, when none is (another key, absent, unreadable),
    ``make()``'s value, kept there for ``key``, and False."""
    kept = read_kept(path)
    if kept.get("key") == key and "value" in kept:
        return kept["value"], True
    value = make()
    write_atomically(path, json.dumps({"key": key, "value": value}))
    return value, False
