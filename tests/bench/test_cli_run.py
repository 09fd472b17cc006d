# SPDX-License-Identifier: MIT
"""`robobench run` as a user meets it: filters that say what was wrong in their own words, and runs that update
the results table they are given (the rows of the builds they ran) instead of replacing it."""

from __future__ import annotations

import shutil
from pathlib import Path

import pandas as pd
import pytest
from fusesoc.vlnv import Vlnv

from repository import REPOSITORY
from robobench import cache
from robobench.build import BuildOutcome, BuildSpec, load_spec
from robobench.cli import main
from robobench.pipeline import longest_first
from robobench.schema import BUILDS, RESULTS, read_table, to_csv

COMMITTED = read_table(REPOSITORY / "reports" / "results.csv", RESULTS)


@pytest.mark.parametrize(("arguments", "message"), [
    (["--toolchain", "vivdo"], "--toolchain vivdo: no such toolchain; the matrix has diamond, quartus, vivado, "
                               "yosys+nextpnr"),
    (["--family", "ECP6"], "--family ECP6: no such family; the matrix has Artix-7, Cyclone 10 LP, ECP5, "
                           "GateMate, Gowin, Nexus, Zynq-7000, iCE40"),
    (["--core", "pwmm"], "--core pwmm: no such core; the matrix has "),
    (["--target", "ulx3"], "--target ulx3: no such target; the matrix has "),
    (["--core", "pwm", "--target", "ulx3s"], "no build matches --core pwm --target ulx3s together"),
    (["--toolchain", "vivado", "--family", "ECP5"], "no build matches --toolchain vivado --family ECP5 together"),
    (["--changed-since", "no-such-ref"], "--changed-since no-such-ref: not a commit of the repository at"),
])
def test_a_filter_that_matches_nothing_says_which_and_why(arguments: list[str], message: str, capsys) -> None:
    assert main(["run", "--list", *arguments]) == 2
    said = capsys.readouterr().err
    assert said.startswith(f"robobench: {message}"), said


def test_the_list_names_every_build() -> None:
    """As many builds as the README says, of each kind."""
    import re

    from robobench.matrix import matrix

    said = re.search(r"lists\s+(\d+)\s+builds,\s+(\d+)\s+open-flow\s+builds\s+that\s+run\s+here\s+and\s+(\d+)\s+vendor"
                     r"\s+builds", (REPOSITORY / "README.md").read_text())  # wherever the text wraps
    assert said, "the README's count of builds"
    entries = matrix()
    vendor = sum(1 for e in entries if e.program)
    assert (len(entries), len(entries) - vendor, vendor) == tuple(int(n) for n in said.groups())


@pytest.fixture
def reports(tmp_path: Path) -> Path:
    """A reports directory holding the committed results and baseline, as a clone has them."""
    out = tmp_path / "reports"
    out.mkdir()
    shutil.copy(REPOSITORY / "reports" / "results.csv", out / "results.csv")
    shutil.copytree(REPOSITORY / "reports" / "baseline", out / "baseline")
    return out


def _key(table: pd.DataFrame) -> pd.Series:
    return table["design"] + "|" + table["target"]


def test_a_filtered_run_updates_its_rows_and_keeps_the_others(reports: Path) -> None:
    assert main(["run", "--core", "pwm", "--reports", str(reports), "--store", str(reports / "store.csv")]) == 0
    after = read_table(reports / "results.csv", RESULTS)
    pwm = after["design"] == "pwm"
    assert set(_key(after[pwm])) == {"pwm|synth_ecp5", "pwm|synth_ice40"}
    assert (after[pwm]["run_date"] > COMMITTED["run_date"].max()).all(), "pwm's rows are this run's"
    others = after[~pwm].reset_index(drop=True)
    pd.testing.assert_frame_equal(others, COMMITTED[COMMITTED["design"] != "pwm"].reset_index(drop=True))
    builds = read_table(reports / "builds.csv", BUILDS)
    assert sorted(builds["target"]) == ["synth_ecp5", "synth_ice40"] and set(builds["status"]) <= {"built", "reused"}
    kept = [line for line in (reports / "goals.md").read_text().splitlines() if "| ulx3s |" in line]
    assert kept and not any("not built" in line for line in kept), "the apps' rows were kept: their goals read"
    summary = (reports / "results.md").read_text()
    assert summary.startswith("# Build results\n\nThe last run: ") and "Rows from commit" in summary


def test_a_results_only_run_writes_the_results_and_the_build_list_alone(tmp_path: Path) -> None:
    """A CI matrix job's run (--results-only): its results, build list and store, and none of what `merge`
    publishes from the jobs' tables (goals, tables, plots, report); the results are a whole run's."""
    reports = tmp_path / "reports"
    assert main(["run", "--core", "pwm", "--reports", str(reports), "--store", str(tmp_path / "store.csv"),
                 "--results-only"]) == 0
    assert sorted(p.name for p in reports.iterdir()) == ["builds.csv", "results.csv", "results.md"]
    results = read_table(reports / "results.csv", RESULTS)
    assert set(_key(results)) == {"pwm|synth_ecp5", "pwm|synth_ice40"}
    assert len(read_table(tmp_path / "store.csv", RESULTS)) == len(results), "a new store holds the run's rows"
    assert main(["merge", str(reports / "results.csv"), "--reports", str(tmp_path / "merged"),
                 "--store", str(tmp_path / "merged" / "store.csv")]) == 0
    assert (tmp_path / "merged" / "goals.md").is_file() and (tmp_path / "merged" / "report.html").is_file()


def test_failed_builds_lose_their_rows_and_say_so(reports: Path, monkeypatch, capsys) -> None:
    def fail(spec, env):
        log = reports / f"{spec.target}.log"
        log.write_text("a tool failed\n")
        return BuildOutcome(spec, 2, 0.5, log)

    monkeypatch.setattr(cache, "build_and_judge", fail)
    assert main(["run", "--core", "pwm", "--rebuild", "--reports", str(reports),
                 "--store", str(reports / "store.csv"), "--results-only"]) == 1
    after = read_table(reports / "results.csv", RESULTS)
    assert "pwm" not in set(after["design"]), "no number outlives the build that made it"
    assert len(after) == len(COMMITTED) - (COMMITTED["design"] == "pwm").sum()
    summary = (reports / "results.md").read_text()
    assert "The last run: 2 failed." in summary
    assert f"- failed: pwm for synth_ecp5 (yosys+nextpnr): exit 2, see {reports / 'synth_ecp5.log'}" in summary
    assert "FAILED pwm for synth_ecp5: exit 2" in capsys.readouterr().out
    assert main(["regress", "--results", str(reports / "results.csv"), "--baseline", str(reports / "baseline")]) == 1
    assert "| missing | pwm | synth_ecp5 |" in capsys.readouterr().out, "the gate sees the lost metrics"


def test_merge_updates_the_merged_builds_and_the_gate_compares_them(reports: Path, capsys) -> None:
    """The nightly collate: each job's results.csv merged; the merged builds are the ones the gate compares."""
    jobs = []
    for design in ("pwm", "uart_rx"):
        job = COMMITTED[COMMITTED["design"] == design].copy()
        if design == "uart_rx":
            job.loc[job["native_name"] == "LUT4", "used"] += 1
        path = reports.parent / f"{design}.csv"
        path.write_text(to_csv(job))
        jobs.append(str(path))
    store = reports / "store.csv"
    assert main(["merge", *jobs, "--reports", str(reports), "--store", str(store)]) == 0
    builds = read_table(reports / "builds.csv", BUILDS)
    assert sorted(set(builds["design"])) == ["pwm", "uart_rx"] and set(builds["status"]) == {"merged"}
    assert len(read_table(reports / "results.csv", RESULTS)) == len(COMMITTED)
    assert len(read_table(store, RESULTS)) == sum(COMMITTED["design"].isin(["pwm", "uart_rx"]))
    capsys.readouterr()
    assert main(["regress", "--results", str(reports / "results.csv"), "--baseline", str(reports / "baseline")]) == 1
    report = capsys.readouterr().out
    assert "| regression | uart_rx | synth_ecp5 | yosys | logic | LUT4 |" in report and "not rebuilt" in report


def test_builds_start_longest_first_and_the_untimed_before_them() -> None:
    """With several builds at once the longest last time start first (a long one started last leaves the other
    workers idle at the end); a build never timed starts before them all."""
    results = read_table(REPOSITORY / "reports" / "results.csv", RESULTS)
    seconds = results[results["resource"] == "seconds"].groupby(["design", "target"])["used"].sum()
    specs = [load_spec(f"fpga-robotics:{core}", target) for core, target in
             [("io:pwm", "synth_ecp5"), ("apps:tracker_3cam", "crosslink_nx_evn"), ("apps:follower_1cam", "ulx3s")]]
    untimed = BuildSpec(Vlnv("fpga-robotics:test:untimed:1.0.0"), "synth_ecp5", "yosys", None)
    timed = [seconds[(spec.design, spec.target)] for spec in specs]
    assert timed[1] > timed[2] > timed[0], "the committed run's times, as the test reads them"
    assert longest_first([*specs, untimed], results) == [3, 1, 2, 0]


def test_every_measurement_names_a_module_that_measures() -> None:
    """`robobench measure NAME` imports its module only when it runs: each module named exists and measures, and
    every measure_*.py of the package is one of them (no second CLI of scripts)."""
    import importlib
    import inspect

    from robobench import cli

    modules = {m.module for m in cli.MEASUREMENTS.values()}
    for module in modules:
        measure = importlib.import_module(module).measure
        assert list(inspect.signature(measure).parameters) == ["args", "reports"], module
    package = Path(cli.__file__).parent
    scripts = {f"robobench.{'.'.join(p.relative_to(package).with_suffix('').parts)}"
               for p in package.rglob("measure_*.py")}
    assert scripts == modules
