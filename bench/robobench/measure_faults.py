# SPDX-License-Identifier: MIT
"""Kill `robobench run` at random moments and check that the rerun ends with the rows of an uninterrupted run.

    robobench measure faults [--kills 50] [--seed 1]

A filtered matrix (three leaf cores' synthesis and the LED demo's ULX3S build, two at a time) is built once
uninterrupted, into a reports directory of its own: the reference. Then, ``--kills`` times: a run with --rebuild
is stopped after a random delay over its whole length (so in yosys, in nextpnr, between builds or while writing)
by Ctrl-C to its process group, SIGTERM to robobench alone, or SIGKILL to its group, chosen at random; the rerun
that follows (no --rebuild) must end with the reference's figures (every count and Fmax the same, every stage
timed), in its results and as the store's latest rows of each build, and must rebuild only what the stopped run
did not finish. Prints the counts and writes reports/faults.md with the machine and the tool versions.
"""

from __future__ import annotations

import argparse
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

import pandas as pd

from robobench.build import load_spec
from robobench.cache import KEY_FILE, build_key
from robobench.fileio import write_atomically
from robobench.machine import describe
from robobench.project import current
from robobench.schema import RESULTS, RUN, read_table
from robobench.store import latest_runs, measured
from robobench.toolchain import tool_environment
from robobench.toolchain.environment import DEFAULT_YOSYS_BACKEND, toolchain_identity

OUT = Path("faults.md")  # in the project's reports directory
FILTERS = ("--core", "pwm", "--core", "uart_rx", "--core", "pulse_data_sync", "--target", "synth_ecp5",
           "--target", "synth_ice40", "--core", "pwm_leds", "--target", "ulx3s")
TIMES = ("seconds", "peak_memory_mb")
SIGNALS = {"Ctrl-C to the group": (signal.SIGINT, True), "SIGTERM to robobench": (signal.SIGTERM, False),
           "SIGKILL to the group": (signal.SIGKILL, True)}


def start(reports: Path, *extra: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "robobench.cli", "run", *FILTERS, "-j", "2", "--reports",
                             str(reports), "--results-only", *extra], cwd=current().root, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)


def figures(table: pd.DataFrame) -> list[tuple]:
    """What a run measured: every row but the times and memory (which differ run to run) as it is, those by name."""
    columns = [c for c in RESULTS.names if c not in (*RUN, "file", "git_commit", "yosys_backend")]
    counted = table[~table["resource"].isin(TIMES)][columns].astype(str)
    timed = table[table["resource"].isin(TIMES)][["design", "target", "tool", "resource"]].astype(str)
    return sorted(counted.itertuples(index=False, name=None)) + sorted(timed.itertuples(index=False, name=None))


def current_keys() -> set[str]:
    """The builds of the filtered matrix whose key is written and current: finished, to be reused."""
    from robobench.matrix import select

    env, done = tool_environment(), set()
    for entry in select(["pwm", "uart_rx", "pulse_data_sync", "pwm_leds"], ["synth_ecp5", "synth_ice40", "ulx3s"]):
        spec = load_spec(entry.vlnv, entry.target)
        key = spec.directory / KEY_FILE
        if key.is_file() and key.read_text().strip() == build_key(spec, env):
            done.add(f"{spec.design} for {spec.target}")
    return done


def measure(args: argparse.Namespace, reports: Path) -> int:
    """Stop ``args.kills`` runs at random moments (``args.seed``), rerun after each, say how many reruns ended
    right, and write it to faults.md in ``reports``."""
    scratch = Path(tempfile.mkdtemp(prefix="robobench_faults_"))
    try:
        return _measure(args.kills, args.seed, reports, scratch)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def _measure(kills: int, seed: int, reports: Path, scratch: Path) -> int:
    chance = random.Random(seed)
    reference_dir = scratch / "reference"
    first = start(reference_dir, "--rebuild")
    started = time.monotonic()
    out, err = first.communicate()
    length = time.monotonic() - started
    if first.returncode != 0:
        raise SystemExit(f"the uninterrupted run failed:\n{out}\n{err}")
    reference = figures(read_table(reference_dir / "results.csv", RESULTS))
    killed = scratch / "killed"
    ways: Counter[str] = Counter()
    moments: Counter[str] = Counter()
    same = rebuilt_only_unfinished = 0
    kill = 0
    while kill < kills:
        way = chance.choice(list(SIGNALS))
        number, group = SIGNALS[way]
        run = start(killed, "--rebuild")
        time.sleep(chance.uniform(0, length))
        if run.poll() is not None:  # it finished first: not a stopped run
            run.communicate()
            continue
        (os.killpg if group else os.kill)(run.pid, number)
        _, said = run.communicate()
        kill += 1
        ways[way] += 1
        moments["while writing" if "nothing written" in said else "while building" if "finished and kept" in said
                else "by SIGKILL, which it cannot see" if run.returncode == -signal.SIGKILL
                else "before its builds started"] += 1
        finished = current_keys()
        rerun = start(killed)
        out, err = rerun.communicate()
        built = {line.split(": ", 1)[1].split(" (")[0] for line in out.splitlines() if line.startswith("built in")}
        if rerun.returncode != 0:
            print(f"kill {kill}: the rerun failed: {err[-500:]}", file=sys.stderr)
            continue
        results_same = figures(read_table(killed / "results.csv", RESULTS)) == reference
        store_same = figures(latest_runs(measured(killed / "store.csv"))) == reference
        same += results_same and store_same
        rebuilt_only_unfinished += not (built & finished)
        verdict = "same rows" if results_same and store_same else "DIFFERENT rows"
        print(f"kill {kill:2d} ({way}): rerun built {len(built)}, {verdict}", flush=True)
    lines = ["# Runs stopped at random moments (robobench measure faults)", "",
             f"On {describe()}, tools: {toolchain_identity(DEFAULT_YOSYS_BACKEND)}.", "",
             f"The filtered matrix `robobench run {' '.join(FILTERS)} -j 2`: its uninterrupted run took "
             f"{length:.1f} s. {kills} runs with --rebuild were stopped after a random delay of 0 to "
             f"{length:.1f} s (seed {seed}), each followed by a rerun without --rebuild.", "",
             "| figure | count |", "|---|---|",
             *[f"| stopped by {way} | {count} |" for way, count in sorted(ways.items())],
             *[f"| stopped {moment} | {count} |" for moment, count in sorted(moments.items())],
             f"| reruns that ended with the rows of an uninterrupted run (results and store) | {same} of "
             f"{kills} |",
             f"| reruns that rebuilt only what the stopped run had not finished | {rebuilt_only_unfinished} of "
             f"{kills} |", ""]
    write_atomically(reports / OUT, "\n".join(lines))
    print("\n".join(lines))
    return 0 if same == kills == rebuilt_only_unfinished else 1

