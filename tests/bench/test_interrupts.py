# SPDX-License-Identifier: MIT
"""A run stopped at any moment (Ctrl-C to its process group, SIGTERM to robobench alone, SIGKILL) keeps no half-built
key and writes nothing; it ends in one line and exit 130; the rerun builds exactly what did not finish and ends with
the rows an uninterrupted run gives (the committed results, made by one)."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import pandas as pd
import pytest

from repository import REPOSITORY
from robobench import store
from robobench.cache import KEY_FILE
from robobench.cli import main
from robobench.schema import RESULTS, read_table

DEMO = REPOSITORY / "build" / "fpga-robotics_demo_pwm_leds_1.0.0" / "ulx3s"
BUILDS = ["--core", "pwm_leds", "--target", "ulx3s", "--core", "pwm", "--target", "synth_ecp5"]
TIMES = ("seconds", "peak_memory_mb")  # what differs between two runs of one build


def start(reports: Path, *extra: str) -> subprocess.Popen:
    """`robobench run` of the LED demo's ULX3S build and pwm's ECP5 synthesis, one at a time, in its own process
    group, as a shell starts a command."""
    return subprocess.Popen([sys.executable, "-m", "robobench.cli", "run", *BUILDS, "-j", "1", "--results-only",
                             "--reports", str(reports), *extra], cwd=REPOSITORY, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)


def when(condition: Callable[[], bool], run: subprocess.Popen, timeout: float = 300) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        assert run.poll() is None, "the run ended before the moment came: " + run.communicate()[1]
        assert time.monotonic() < deadline, "the moment never came"
        time.sleep(0.02)


def stages() -> str:
    path = DEMO / "stages.jsonl"
    return path.read_text() if path.is_file() else ""


def in_yosys() -> bool:
    return (DEMO / "yosys.log").is_file() and not stages()


def in_nextpnr() -> bool:
    return '"stage": "yosys"' in stages() and (DEMO / "next.log").is_file() and "nextpnr" not in stages()


def stopped(run: subprocess.Popen, how: Callable[[int], None]) -> tuple[int, str, str]:
    how(run.pid)
    out, err = run.communicate(timeout=120)
    return run.returncode, out, err


def to_the_group(number: int) -> Callable[[int], None]:
    return lambda pid: os.killpg(pid, number)  # Ctrl-C in a terminal: every process of the command


def to_robobench(number: int) -> Callable[[int], None]:
    return lambda pid: os.kill(pid, number)  # `kill PID`, a CI runner cancelling: robobench alone


def figures(table: pd.DataFrame) -> list[tuple]:
    """What a run measured, without the times and memory that differ between two runs of one build, and without
    where the report files were."""
    rows = table[~table["resource"].isin(TIMES)]
    columns = [c for c in RESULTS.names if c not in (*store.RUN, "file", "git_commit", "yosys_backend")]
    timed = table[table["resource"].isin(TIMES)][["design", "target", "tool", "resource"]]
    return sorted(rows[columns].astype(str).itertuples(index=False, name=None)) + \
        sorted(timed.astype(str).itertuples(index=False, name=None))


def uninterrupted() -> list[tuple]:
    committed = read_table(REPOSITORY / "reports" / "results.csv", RESULTS)
    ours = committed[((committed["design"] == "pwm_leds") & (committed["target"] == "ulx3s"))
                     | ((committed["design"] == "pwm") & (committed["target"] == "synth_ecp5"))]
    return figures(ours)


def test_a_run_stopped_in_any_tool_keeps_nothing_and_the_rerun_builds_what_did_not_finish(tmp_path: Path) -> None:
    reports = tmp_path / "reports"
    assert main(["run", "--core", "pwm", "--target", "synth_ecp5", "--reports", str(tmp_path / "before"),
                 "--results-only"]) == 0  # pwm's synthesis finished: the rerun must keep it
    shutil.rmtree(DEMO, ignore_errors=True)  # every file of the build directory is this run's
    moments = [("Ctrl-C in yosys", in_yosys, to_the_group(signal.SIGINT)),
               ("SIGTERM in nextpnr", in_nextpnr, to_robobench(signal.SIGTERM)),
               ("SIGKILL in nextpnr", in_nextpnr, to_the_group(signal.SIGKILL))]
    for moment, condition, how in moments:
        run = start(reports, "--rebuild")
        when(condition, run)
        status, out, err = stopped(run, how)
        assert not (DEMO / KEY_FILE).exists(), f"{moment}: no key for a build that did not finish"
        assert not reports.exists() or not any(reports.iterdir()), f"{moment}: nothing written"
        if how is not moments[2][2]:
            assert status == 130, f"{moment}: {status}\n{out}\n{err}"
            assert err.splitlines()[-1] == "robobench: interrupted; 0 builds finished and kept, 1 discarded, 1 not " \
                                           "started", f"{moment}: {err}"
            assert "Traceback" not in err, err
        time.sleep(0.5)
        assert not [p for p in Path("/proc").glob("[0-9]*") if _under(p, run.pid)], f"{moment}: a tool outlived it"
    rerun = start(reports)
    out, err = rerun.communicate(timeout=600)
    assert rerun.returncode == 0, err
    builds = [line.split(" s: ")[-1].split(" (")[0] if line.startswith("built") else line.split(" (")[0]
              for line in out.splitlines() if line.startswith(("built in", "unchanged"))]
    assert builds == ["pwm_leds for ulx3s", "unchanged, reused: pwm for synth_ecp5"], out
    assert figures(read_table(reports / "results.csv", RESULTS)) == uninterrupted()


def _under(proc: Path, pid: int) -> bool:
    """A process of the stopped run's group still alive (not a zombie)."""
    try:
        stat = (proc / "stat").read_text()
    except OSError:
        return False
    fields = stat[stat.rindex(")") + 2:].split()
    return fields[0] != "Z" and int(fields[2]) == pid


def test_a_run_stopped_between_builds_keeps_the_finished_one(tmp_path: Path) -> None:
    reports = tmp_path / "reports"
    run = start(reports, "--rebuild")
    first = run.stdout.readline()
    assert first.startswith("built in"), first
    status, _, err = stopped(run, to_the_group(signal.SIGINT))
    assert status == 130 and "robobench: interrupted; 1 build finished and kept" in err.splitlines()[-1], err
    assert not reports.exists() or not any(reports.iterdir())
    rerun = start(reports)
    out, err = rerun.communicate(timeout=600)
    assert rerun.returncode == 0, err
    assert out.splitlines()[0].startswith("unchanged, reused: pwm_leds"), "the finished build is kept"
    assert figures(read_table(reports / "results.csv", RESULTS)) == uninterrupted()


@pytest.mark.parametrize("where", ["robobench.store.write_atomically", "robobench.publish.write_plots"])
def test_ctrl_c_while_writing_leaves_every_file_as_it_was(where: str, tmp_path: Path, monkeypatch, capsys) -> None:
    """Ctrl-C while the store or the plots are written: the results, build list, store and tables are as the last
    run left them, and the command says so in one line."""
    reports = tmp_path / "reports"
    assert main(["run", "--core", "pwm", "--reports", str(reports)]) == 0
    before = {path: path.read_bytes() for path in reports.rglob("*") if path.is_file()}

    def interrupted(*_args, **_kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(where, interrupted)
    capsys.readouterr()
    assert main(["run", "--core", "pwm", "--rebuild", "--reports", str(reports)]) == 130
    assert capsys.readouterr().err.splitlines()[-1] == ("robobench: interrupted; 2 builds finished and kept, 0 "
                                                        "discarded; nothing written")
    after = {path: path.read_bytes() for path in reports.rglob("*") if path.is_file()}
    assert after == before
