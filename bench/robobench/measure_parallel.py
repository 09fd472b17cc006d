# SPDX-License-Identifier: MIT
"""Measure what parallel builds buy: the whole matrix built cold with ``-j 2`` and with ``-j 1``, in one sitting.

    robobench measure parallel [--jobs 2] [--core NAME ...] [--target NAME ...]

Each pass is `robobench run --rebuild -j N` (every build made again, none taken from the cache), its own process
as a user would start it, writing to a copy of reports/ in a temporary directory so the committed files are left
as they are. The wider pass goes first, so a file cache warmed by the first pass favours the serial one, never
the ratio. Prints each pass's wall and CPU time and the ratio, and writes reports/parallel_builds.md with the
machine and the tool versions. ``--core`` and ``--target`` narrow the matrix as `robobench run` does; the
committed figure is of the whole matrix.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from robobench.fileio import write_atomically
from robobench.machine import describe
from robobench.measure_store import scratch_reports
from robobench.names import STORE_NAME
from robobench.project import current, shown
from robobench.toolchain.environment import DEFAULT_YOSYS_BACKEND, toolchain_identity

OUT = Path("parallel_builds.md")  # in the project's reports directory


def children_cpu_seconds() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def build_pass(jobs: int, narrowing: list[str], scratch: Path) -> tuple[float, float, int]:
    """Wall seconds, CPU seconds and builds made (or that did not fit) of one cold `robobench run` with ``jobs``
    builds at once."""
    reports = scratch / f"reports_j{jobs}"
    scratch_reports(reports)
    command = [sys.executable, "-m", "robobench.cli", "run", "--rebuild", "-j", str(jobs), "--json",
               "--reports", str(reports), "--store", str(reports / STORE_NAME), *narrowing]
    cpu, start = children_cpu_seconds(), time.perf_counter()
    done = subprocess.run(command, cwd=current().root, capture_output=True, text=True)
    wall, cpu = time.perf_counter() - start, children_cpu_seconds() - cpu
    if done.returncode != 0:
        raise SystemExit(f"robobench run -j {jobs} failed (exit {done.returncode}):\n"
                         f"{(done.stdout + done.stderr)[-3000:]}")
    lines = [json.loads(line) for line in done.stdout.splitlines() if line.startswith("{")]
    return wall, cpu, sum(1 for line in lines if line["status"] != "skipped")  # vendor builds without the tool


def measure(args: argparse.Namespace, reports: Path) -> int:
    narrowing = [*(f"--core={core}" for core in args.core), *(f"--target={target}" for target in args.target)]
    passes: dict[int, tuple[float, float, int]] = {}
    with tempfile.TemporaryDirectory() as scratch:
        for jobs in (args.jobs, 1):
            passes[jobs] = build_pass(jobs, narrowing, Path(scratch))
            wall, cpu, builds = passes[jobs]
            print(f"-j {jobs}: {builds} builds in {wall:.0f} s wall, {cpu:.0f} CPU s", flush=True)
    ratio = passes[1][0] / passes[args.jobs][0]
    print(f"-j {args.jobs} is {ratio:.2f}x as fast as -j 1")
    if narrowing:
        return 0  # a part of the matrix is a check of the script, not the figure the project commits
    lines = [
        f"# Parallel builds: the whole matrix cold, -j {args.jobs} against -j 1",
        "",
        f"Measured by `robobench measure parallel` on {describe()}, {time.strftime('%Y-%m-%d')}, with "
        f"{toolchain_identity(DEFAULT_YOSYS_BACKEND)}. Each pass is `robobench run --rebuild -j N` of the whole "
        f"matrix, its own process, the -j {args.jobs} pass first; CPU time is the pass's processes' user + "
        "system time.",
        "",
        "| pass | builds | wall time | CPU time | CPU busy |",
        "|---|---|---|---|---|",
        *(f"| -j {jobs} | {builds} | {wall / 60:.1f} min ({wall:.0f} s) | {cpu:.0f} s | {cpu / wall:.2f} of "
          f"{os.cpu_count()} cores |" for jobs, (wall, cpu, builds) in passes.items()),
        "",
        f"**-j {args.jobs} is {ratio:.2f}x as fast as -j 1** (wall time of -j 1 / wall time of -j {args.jobs}; "
        "higher is better; the goal is at least 1.7).",
        "",
    ]
    write_atomically(reports / OUT, "\n".join(lines))
    print(f"wrote {shown(reports / OUT)}")
    return 0

