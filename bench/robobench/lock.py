# SPDX-License-Identifier: MIT
"""One `robobench run` (or merge) at a time in a checkout: runs share the build tree and read, update and rename
the same results table and store, so a second run waits for the first instead of losing its rows."""

from __future__ import annotations

import fcntl
import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from robobench.project import current

LOCK_NAME = ".robobench.lock"


@contextmanager
def holding_the_build_tree(build_root: Path | None = None) -> Iterator[None]:
    """Hold ``build_root``'s lock (the current project's build tree by default) for the block; while another process
    holds it, say so once and wait."""
    with holding(build_root or current().build, "run"):
        yield


@contextmanager
def holding(directory: Path, what: str) -> Iterator[None]:
    """Hold ``directory``'s lock for the block, for a ``what`` (a run, a model build); while another process holds
    it, say so once and wait."""
    directory.mkdir(parents=True, exist_ok=True)
    with open(directory / LOCK_NAME, "a+", encoding="utf-8") as lock:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            lock.seek(0)
            holder = lock.read().strip() or "unknown"
            print(f"robobench: another {what} (pid {holder}) holds {directory.name}/, waiting", file=sys.stderr,
                  flush=True)
            fcntl.flock(lock, fcntl.LOCK_EX)
        lock.seek(0)
        lock.truncate()
        lock.write(f"{os.getpid()}\n")
        lock.flush()
        try:
            yield
        finally:
            lock.seek(0)
            lock.truncate()
            fcntl.flock(lock, fcntl.LOCK_UN)
