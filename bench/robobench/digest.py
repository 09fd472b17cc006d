# SPDX-License-Identifier: MIT
"""What files derived from the reports (parsed records, tables, figures) follow from besides their data:
robobench's own code and the published data it reads. A change to any of them makes those files stale."""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable
from functools import cache
from pathlib import Path

from robobench import fileio, paper
from robobench.fileio import read_kept, write_atomically
from robobench.project import current

STAMPS = "written"  # in the build tree, a stamp per derived output written: see unless_written


@cache
def code_digest() -> str:
    """SHA-256 of robobench's Python sources and the paper's data: once a process."""
    digest = hashlib.sha256()
    package = Path(__file__).parent
    data = paper.published_path().parent
    for base, sources in ((package, sorted(package.rglob("*.py"))), (data, sorted(data.glob("*")))):
        for source in sources:
            digest.update(str(source.relative_to(base)).encode() + b"\0" + source.read_bytes())
    return digest.hexdigest()


def _file_hashes(paths: list[Path]) -> dict[str, str]:
    return {str(path): hashlib.sha256(fileio.read_bytes(path)).hexdigest() for path in paths}


def unless_written(inputs: list[str], write: Callable[[], list[Path]]) -> list[Path]:
    """``write()`` (which writes files and returns their paths), unless the files it wrote last time from the same
    ``inputs`` (its data as text, options, where the files go) and the same code are there as it left them: a
    figure or table is the same bytes from the same data, so a no-op run skips rendering it. The stamps live
    under build/ with each file's hash, so a file edited or removed since is written again."""
    stamp = current().build / STAMPS / hashlib.sha256("\0".join([code_digest(), *inputs]).encode()).hexdigest()
    kept = read_kept(stamp)
    paths = [Path(name) for name in kept]
    if kept and all(fileio.exists(path) for path in paths) and _file_hashes(paths) == kept:
        return paths
    written = write()
    write_atomically(stamp, json.dumps(_file_hashes(written)))
    return written
