# SPDX-License-Identifier: MIT
"""Writing results so that a reader never sees half a file."""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Callable
from pathlib import Path

_UMASK = os.umask(0)
os.umask(_UMASK)


def write_atomically(path: Path, content: str | bytes) -> None:
    """Write ``content`` (text, or bytes as they are) to a temporary file beside ``path``, then rename it over
    ``path``."""
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        if isinstance(content, bytes):
            with os.fdopen(handle, "wb") as binary:
                binary.write(content)
        else:
            with os.fdopen(handle, "w", encoding="utf-8", newline="") as stream:
                stream.write(content)
        os.chmod(temporary, 0o666 & ~_UMASK)  # mkstemp makes 0600; the result is an ordinary file
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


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
