# SPDX-License-Identifier: MIT
"""The build cache and the store under interruption: a key changes exactly when a build input does, a no-op rerun
reuses every build (and records so in a line a build, not in copied rows), and a run killed mid-way leaves a
readable store that the rerun completes."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
from fusesoc.vlnv import Vlnv

from conftest import FIXTURES
from repository import REPOSITORY
from robobench.build import BuildSpec, load_spec, read_reports
from robobench.cache import RECORDS_FILE, build_key, kept_toolchain_identity, remembered_records
from robobench.parsers.builddir import NEXTPNR_REPORT
from robobench.parsers.common import ReportNote
from robobench.schema import RESULTS, read_table, to_csv
from robobench.store import load, reuses_path
from robobench.toolchain import tool_environment

CORES = ["pwm", "uart_rx", "pulse_data_sync"]


def test_key_follows_the_inputs() -> None:
    env = tool_environment()
    uart = load_spec("fpga-robotics:io:uart_rx", "synth_ecp5")
    angle = load_spec("fpga-robotics:io:angle_rx", "synth_ecp5")
    pwm = load_spec("fpga-robotics:io:pwm", "synth_ecp5")
    before = {spec.design: build_key(spec, env) for spec in (uart, angle, pwm)}
    assert build_key(uart, env) == before["uart_rx"], "a key is a function of the inputs"
    assert build_key(load_spec("fpga-robotics:io:uart_rx", "synth_ice40"), env) != before["uart_rx"]
    assert build_key(uart, {**env, "ROBOBENCH_YOSYS": "yowasp"}) != before["uart_rx"]
    source = REPOSITORY / "cores" / "io" / "uart_rx" / "uart_rx.v"
    text = source.read_text()
    try:
        source.write_text(text + "// a change\n")
        after = {spec.design: build_key(spec, env) for spec in (uart, angle, pwm)}
    finally:
        source.write_text(text)
    assert after["uart_rx"] != before["uart_rx"] and after["angle_rx"] != before["angle_rx"], "it and its users"
    assert after["pwm"] == before["pwm"], "nothing else"


def run(tmp_path: Path, *extra: str) -> subprocess.Popen:
    command = [sys.executable, "-m", "robobench.cli", "run", "-j", "1", "--reports", str(tmp_path / "reports"),
               "--store", str(tmp_path / "store.csv"), "--results-only", *[w for c in CORES for w in ("--core", c)],
               *extra]  # the store is the point: the tables and plots are another test's
    return subprocess.Popen(command, cwd=REPOSITORY, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            start_new_session=True)


def test_killed_run_leaves_a_readable_store_and_the_rerun_completes(tmp_path: Path) -> None:
    store = tmp_path / "store.csv"
    earlier = read_table(REPOSITORY / "reports" / "results.csv", RESULTS).head(3).assign(design="earlier")
    store.write_text(to_csv(earlier))  # an earlier run's rows
    first = run(tmp_path, "--rebuild")
    for line in first.stdout:  # killed once one build has finished and the others have not (-j 1, flushed lines)
        if line.startswith("built in"):
            break
    os.killpg(first.pid, signal.SIGKILL)
    first.wait()
    assert list(pd.read_csv(store)["design"]) == ["earlier"] * 3, "the store is whole: untouched by the killed run"
    second = run(tmp_path)
    said, _ = second.communicate(timeout=600)
    assert second.returncode == 0, said
    built = [line for line in said.splitlines() if line.startswith(("built in", "unchanged, reused"))]
    assert len(built) == 2 * len(CORES), said
    assert any(line.startswith("unchanged, reused") for line in built), "finished builds were not redone"
    rows = pd.read_csv(store)
    assert set(rows["design"]) == {"earlier", *CORES}
    third = run(tmp_path)
    said, _ = third.communicate(timeout=120)
    assert said.count("unchanged, reused") == 2 * len(CORES), "a no-op rerun reuses everything"
    assert pd.read_csv(store).equals(rows), "and copies no row into the store: it records each build's reuse"
    assert len(pd.read_csv(reuses_path(store))) == 2 * len(CORES)
    assert load(store)["run_date"].nunique() == 3, "the earlier rows, the run that built, the run that reused"


def test_a_reused_build_gives_the_records_and_notes_its_reports_give(tmp_path: Path, monkeypatch) -> None:
    """remembered_records equals reading the reports (records and notes), reads them once, and reads them again
    when a file of the build directory changes."""
    spec = BuildSpec(Vlnv("fpga-robotics:test:remembered:1.0.0"), "alhambra2", "icestorm", "iCE40HX4K-TQ144",
                     "iCE40", build_root=Path("build") / "tests" / tmp_path.name)
    work_root = REPOSITORY / spec.work_root
    work_root.mkdir(parents=True)
    try:
        report = work_root / NEXTPNR_REPORT
        shutil.copy(FIXTURES / "nextpnr" / "nextpnr-ice40-0.11.1_hx8k_pll_counter_report.json", report)
        with pytest.warns(ReportNote) as direct:
            expected = read_reports(spec)
        assert any(r.native_name == "ICESTORM_LC" and r.used for r in expected), "the report's own records"
        for _ in range(2):  # read and remembered, then remembered: the same records and the same notes
            with pytest.warns(ReportNote) as again:
                assert remembered_records(spec, "key") == expected
            assert [str(w.message) for w in again] == [str(w.message) for w in direct]

        (work_root / RECORDS_FILE).write_text('{"key": "cut')  # what it kept, cut short: read again, no error
        assert remembered_records(spec, "key") == expected

        def reading(_spec: BuildSpec) -> list:
            raise AssertionError("read the reports again")

        monkeypatch.setattr("robobench.cache.read_reports", reading)
        with pytest.warns(ReportNote):
            assert remembered_records(spec, "key") == expected, "the second reuse parses nothing"
        with pytest.raises(AssertionError, match="again"):
            remembered_records(spec, "another key")  # the build's inputs changed
        report.write_text(report.read_text() + " ")
        with pytest.raises(AssertionError, match="again"):
            remembered_records(spec, "key")  # a file of its directory changed
    finally:
        shutil.rmtree(REPOSITORY / spec.build_root)


def test_the_toolchain_identity_is_asked_once_until_a_tool_package_changes(tmp_path: Path, monkeypatch) -> None:
    asked = []
    monkeypatch.setattr("robobench.cache.IDENTITY", tmp_path / "identity.json")
    monkeypatch.setattr("robobench.cache.nextpnr_version", lambda tool: asked.append(tool) or "0.11")
    monkeypatch.setattr("robobench.cache.verilator_version", lambda: asked.append("verilator") or "5")
    monkeypatch.setattr("robobench.cache.toolchain_identity", lambda backend: f"tools with {backend}")
    assert kept_toolchain_identity("pyosys") == "tools with pyosys" and len(asked) == 6, "every tool asked"
    assert kept_toolchain_identity("pyosys") == "tools with pyosys" and len(asked) == 6, "none asked again"
    assert kept_toolchain_identity("yowasp") == "tools with yowasp" and len(asked) == 12, "another backend"
    monkeypatch.setattr("robobench.cache._version", lambda package: "9.9")  # every package upgraded
    assert kept_toolchain_identity("yowasp") == "tools with yowasp" and len(asked) == 18
