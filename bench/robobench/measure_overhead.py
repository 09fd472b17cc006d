# SPDX-License-Identifier: MIT
"""Measure what the pipeline costs over the tools it runs.

    robobench measure overhead [--pairs 5] [--noops 5]

Pair by pair, in turn (so a slow spell of the machine falls on both sides): one build of the LED demo for the
ULX3S by ``robobench run --core pwm_leds --target ulx3s --rebuild`` (into a copy of the reports directory, so the
committed one is left as it is), then with ``--results-only``, and by plain ``fusesoc run --target ulx3s
fpga-robotics:demo:pwm_leds`` in ``robobench env``'s environment, its work root removed first so it builds
everything. The ratios of the medians are the overhead (1.0: none). Then no-op reruns: of that one build, and of
the whole matrix, the first after the builds above and the median of ``--noops`` more. Each command is its own
process as a user would start it. Prints the figures and writes overhead.md of the reports directory with the
machine and the tool versions.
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

from robobench.build import load_spec
from robobench.errors import RobobenchError
from robobench.fileio import write_atomically
from robobench.machine import describe
from robobench.measure_store import run, scratch_reports
from robobench.project import current, shown
from robobench.toolchain import tool_environment
from robobench.toolchain.environment import DEFAULT_YOSYS_BACKEND, toolchain_identity

OUT = Path("overhead.md")  # in the reports directory
CORE, TARGET = "fpga-robotics:demo:pwm_leds", "ulx3s"
# The goals of the issue that asked for this measurement: the tools' own time is the limit.
RATIO_GOAL, MATRIX_NOOP_GOAL_S, ONE_NOOP_GOAL_S = 1.1, 2.0, 0.5


def plain_fusesoc(env: dict[str, str]) -> float:
    """Wall seconds of `fusesoc run` of the build, in robobench env's environment."""
    command = [str(Path(sys.executable).parent / "fusesoc"), "run", "--target", TARGET, CORE]
    start = time.perf_counter()
    done = subprocess.run(command, cwd=current().root, capture_output=True, text=True, env=env)
    if done.returncode != 0:
        raise RobobenchError(f"{' '.join(command)} failed (exit {done.returncode}):\n"
                             f"{(done.stdout + done.stderr)[-2000:]}")
    return time.perf_counter() - start


def summary(one: list[float], results_only: list[float], plain: list[float], one_noop: list[float],
            first_matrix_noop: float, matrix_noop: list[float]) -> list[tuple[str, str, str, bool]]:
    """(what, figure, goal, met) rows: medians, and the ratios of the medians (robobench over plain fusesoc)."""
    base = statistics.median(plain)
    ratio, ratio_results = statistics.median(one) / base, statistics.median(results_only) / base
    return [
        ("one build by robobench run, over plain fusesoc run", f"{ratio:.2f}x ({statistics.median(one):.1f} s "
         f"against {base:.1f} s)", f"<= {RATIO_GOAL}x", ratio <= RATIO_GOAL),
        ("the same with --results-only", f"{ratio_results:.2f}x ({statistics.median(results_only):.1f} s)",
         f"<= {RATIO_GOAL}x", ratio_results <= RATIO_GOAL),
        ("a no-op rerun of that one build", f"{statistics.median(one_noop):.2f} s", f"< {ONE_NOOP_GOAL_S} s",
         statistics.median(one_noop) < ONE_NOOP_GOAL_S),
        ("the first no-op rerun of the whole matrix after them", f"{first_matrix_noop:.2f} s",
         f"< {MATRIX_NOOP_GOAL_S} s", first_matrix_noop < MATRIX_NOOP_GOAL_S),
        ("a no-op rerun of the whole matrix, then", f"{statistics.median(matrix_noop):.2f} s (median of "
         f"{len(matrix_noop)})", f"< {MATRIX_NOOP_GOAL_S} s", statistics.median(matrix_noop) < MATRIX_NOOP_GOAL_S),
    ]


def measure(args: argparse.Namespace, reports: Path) -> int:
    env = tool_environment()
    work_root = load_spec(CORE, TARGET).directory
    one, results_only, plain, one_noop, matrix_noop = [], [], [], [], []
    with tempfile.TemporaryDirectory() as scratch:
        copy = Path(scratch) / "reports"
        scratch_reports(copy)
        narrow = ("--core", "pwm_leds", "--target", TARGET)
        for pair in range(1, args.pairs + 1):
            shutil.rmtree(work_root, ignore_errors=True)
            plain.append(plain_fusesoc(env))
            results_only.append(run(copy, *narrow, "--rebuild", "--results-only"))
            one.append(run(copy, *narrow, "--rebuild"))
            print(f"pair {pair}: robobench {one[-1]:.1f} s, --results-only {results_only[-1]:.1f} s, fusesoc "
                  f"{plain[-1]:.1f} s", flush=True)
        for _ in range(args.noops):
            one_noop.append(run(copy, *narrow))
        first_matrix_noop = run(copy)
        for _ in range(args.noops):
            matrix_noop.append(run(copy))
    rows = summary(one, results_only, plain, one_noop, first_matrix_noop, matrix_noop)
    lines = [
        "# What the pipeline costs over the tools it runs",
        "",
        f"Measured by `robobench measure overhead --pairs {args.pairs} --noops {args.noops}` on {describe()}, "
        f"{time.strftime('%Y-%m-%d')}, with {toolchain_identity(DEFAULT_YOSYS_BACKEND)}. The build is the LED "
        f"demo for the ULX3S ({CORE}, target {TARGET}), made {args.pairs} times each way in turn: by `robobench run "
        "--core pwm_leds --target ulx3s --rebuild` (tables, plots and report page included), with "
        "`--results-only`, and by plain `fusesoc run` in `robobench env`'s environment from an empty work root. "
        "Ratios are of the medians; lower is better.",
        "",
        "| what | measured | goal | met |",
        "|---|---|---|---|",
        *(f"| {what} | {figure} | {goal} | {'yes' if met else 'no'} |" for what, figure, goal, met in rows),
        "",
    ]
    write_atomically(reports / OUT, "\n".join(lines))
    for what, figure, goal, met in rows:
        print(f"{what}: {figure} (goal {goal}: {'met' if met else 'missed'})")
    print(f"wrote {shown(reports / OUT)}")
    return 0
