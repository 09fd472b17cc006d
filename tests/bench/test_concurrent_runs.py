# SPDX-License-Identifier: MIT
"""Two `robobench run`s at once in one checkout: the second waits for the first (saying who holds build/), and the
store keeps every row of both, where a read-modify-rename each could have lost the other's; a broken store or
results table still fails at once, without waiting for the run that holds the lock."""

from __future__ import annotations

import fcntl
import os
import subprocess
import sys
import time
from pathlib import Path

from repository import REPOSITORY
from robobench.lock import LOCK_NAME
from robobench.schema import RESULTS, read_table
from robobench.store import load


def start(reports: Path) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "robobench.cli", "run", "--core", "pwm", "--target", "synth_ice40",
                             "--rebuild", "--reports", str(reports), "--store", str(reports / "store.csv"),
                             "--results-only"],
                            cwd=REPOSITORY, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def held_lock():
    """The build tree's lock file, as a run opens it (build/ may not exist yet in a fresh clone)."""
    (REPOSITORY / "build").mkdir(exist_ok=True)
    return open(REPOSITORY / "build" / LOCK_NAME, "a+", encoding="utf-8")


def test_a_second_run_waits_and_the_store_keeps_both(tmp_path: Path) -> None:
    reports = tmp_path / "reports"
    with held_lock() as held:  # this test is "the first run"
        fcntl.flock(held, fcntl.LOCK_EX)
        held.seek(0)
        held.truncate()
        held.write(f"{os.getpid()}\n")
        held.flush()
        first, second = start(reports), start(reports)
        waiting = first.stderr.readline()
        time.sleep(1)  # the second has had time to do anything it would do without the lock
        assert waiting == f"robobench: another run (pid {os.getpid()}) holds build/, waiting\n"
        assert not reports.exists(), "nothing is read or written before the lock is held"
        fcntl.flock(held, fcntl.LOCK_UN)
    for run in (first, second):
        out, err = run.communicate(timeout=600)
        assert run.returncode == 0, out + err
    results = read_table(reports / "results.csv", RESULTS)
    store = load(reports / "store.csv")  # the store holds results rows (two rebuilds: two measurements)
    assert len(results) > 0 and len(store) == 2 * len(results)  # both runs' rows, one results table


def test_a_broken_store_fails_at_once_while_another_run_holds_the_lock(tmp_path: Path) -> None:
    broken = tmp_path / "store.csv"
    broken.write_text("design,x\nd,1\n")
    with held_lock() as held:
        fcntl.flock(held, fcntl.LOCK_EX)
        said = subprocess.run([sys.executable, "-m", "robobench.cli", "run", "--core", "pwm", "--reports",
                               str(tmp_path / "reports"), "--store", str(broken)],
                              cwd=REPOSITORY, capture_output=True, text=True, timeout=60)
    assert said.returncode == 2 and said.stderr.startswith(f"robobench: {broken}:1: expected "), said.stderr
