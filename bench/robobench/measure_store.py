# SPDX-License-Identifier: MIT
"""Measure a no-op rerun and what it adds to the store: `robobench run` again and again on an unchanged tree.

    robobench measure store [--runs 100]

Works on a copy of reports/ (results, baseline, store) in a temporary directory, so the committed files are left
as they are. One run first brings every build up to date (not timed); then ``--runs`` timed runs of the whole
matrix, each a separate `robobench run` process as a user would start it. Prints the rerun times and the sizes of
store.csv and store_reuses.csv before and after, and writes reports/store_growth.md with the machine and the tool
versions.
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from robobench.fileio import write_atomically
from robobench.machine import describe
from robobench.names import STORE_NAME
from robobench.project import current, shown
from robobench.schema import RESULTS, read_table
from robobench.store import reuses_path
from robobench.toolchain.environment import DEFAULT_YOSYS_BACKEND, toolchain_identity

OUT = Path("store_growth.md")  # in the project's reports directory


def sizes(store: Path) -> tuple[int, int, int]:
    """Bytes of the store, bytes of its reuse list, rows of the store."""
    reuses = reuses_path(store)
    return (store.stat().st_size if store.is_file() else 0, reuses.stat().st_size if reuses.is_file() else 0,
            len(read_table(store, RESULTS)) if store.is_file() else 0)


def scratch_reports(reports: Path) -> None:
    """Copy what a run reads of the committed reports/ (results, builds, store, baseline) into ``reports``."""
    reports.mkdir(parents=True)
    for name in ("results.csv", "builds.csv", STORE_NAME, reuses_path(Path(STORE_NAME)).name):
        if (current().own_reports / name).is_file():
            shutil.copy2(current().own_reports / name, reports / name)
    shutil.copytree(current().own_reports / "baseline", reports / "baseline")


def run(reports: Path, *options: str) -> float:
    """Wall seconds of one `robobench run` into ``reports`` (its store there too), its own process as a user's."""
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "robobench.cli", "run", "--reports", str(reports), "--store",
                           str(reports / STORE_NAME), *options], cwd=current().root, capture_output=True, text=True)
    if done.returncode != 0:
        raise SystemExit(f"robobench run failed (exit {done.returncode}):\n{(done.stdout + done.stderr)[-3000:]}")
    return time.perf_counter() - start


def measure(args: argparse.Namespace, reports: Path) -> int:
    with tempfile.TemporaryDirectory() as scratch:
        copy = Path(scratch) / "reports"
        scratch_reports(copy)
        store = copy / STORE_NAME
        print(f"bringing every build up to date: {run(copy):.1f} s", flush=True)
        before = sizes(store)
        times = []
        for number in range(1, args.runs + 1):
            times.append(run(copy))
            print(f"no-op run {number}: {times[-1]:.2f} s", flush=True)
        after = sizes(store)
    grown, reuse_bytes = after[0] - before[0], after[1] - before[1]
    summary = (f"{args.runs} no-op runs: median {statistics.median(times):.2f} s (fastest {min(times):.2f}, slowest "
               f"{max(times):.2f}); store.csv {before[0]} -> {after[0]} bytes ({before[2]} -> {after[2]} rows), "
               f"store_reuses.csv {before[1]} -> {after[1]} bytes ({reuse_bytes / args.runs:.0f} bytes a run)")
    print(summary)
    lines = [
        "# The store after no-op reruns, and the rerun's time",
        "",
        f"Measured by `robobench measure store --runs {args.runs}` on {describe()}, "
        f"{time.strftime('%Y-%m-%d')}, with {toolchain_identity(DEFAULT_YOSYS_BACKEND)}. Each run is "
        "`robobench run` of the whole matrix, its own process, after one run that brought every build up to "
        "date; the committed reports/ is copied first and left alone.",
        "",
        "| figure | value |",
        "|---|---|",
        f"| no-op run, median of {args.runs} | {statistics.median(times):.2f} s |",
        f"| fastest / slowest | {min(times):.2f} s / {max(times):.2f} s |",
        f"| store.csv before / after | {before[0]} / {after[0]} bytes ({before[2]} / {after[2]} rows; "
        f"{grown} bytes more) |",
        f"| store_reuses.csv before / after | {before[1]} / {after[1]} bytes ({reuse_bytes / args.runs:.0f} bytes a "
        "run: a line per reused build) |",
        "",
        "A run whose builds are all reused adds no row to store.csv: each build's reuse is one line naming the run "
        "it repeats (`robobench.store`). Before that, each no-op run appended every row of the results again.",
        "",
    ]
    write_atomically(reports / OUT, "\n".join(lines))
    print(f"wrote {shown(reports / OUT)}")
    return 0

