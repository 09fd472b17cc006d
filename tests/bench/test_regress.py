# SPDX-License-Identifier: MIT
"""The regression gate by injection, through the files and the command line CI uses: the committed baseline
(reports/baseline/results.csv, a real run) against runs of every kind (the whole matrix, only yosys rows of
leaf cores, only iCE40 builds, only an imported Diamond report), each with +1 block RAM, +1 % logic and -10 %
Fmax injected (where the run has the metric): each fails, and so does any Fmax change. An improvement passes, and
so do run times and memory, which are reported; other tool versions are incomparable; a gate that compares
nothing fails unless a rule allows it."""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path

import pandas as pd
import pytest

from conftest import FIXTURES
from repository import REPOSITORY
from robobench import regress
from robobench.cli import main
from robobench.parsers.detect import parse_file
from robobench.results import provenance, records_table
from robobench.schema import RESULTS, read_table, to_csv

BASELINE_DIR = REPOSITORY / "reports" / "baseline"
BASELINE = read_table(BASELINE_DIR / "results.csv", RESULTS)
RULES = regress.load_rules(regress.DEFAULT_RULES)
DIAMOND = pd.concat([records_table(parse_file(FIXTURES / "diamond" / f"diamond3.13_lfe5u85f_sdr_hls_top_impl.{suffix}"),
                          "follower_1cam", "ulx3s_diamond", "diamond", provenance()) for suffix in ("mrp", "twr")],
                    ignore_index=True)


def _leaf(table: pd.DataFrame) -> pd.DataFrame:
    return table[table["target"].isin(["synth_ecp5", "synth_ice40"])]


def _ice40(table: pd.DataFrame) -> pd.DataFrame:
    """Every row of the builds for an iCE40 part (a build's stage timings name no family of their own)."""
    builds = table[["design", "target"]].agg("|".join, axis=1)
    return table[builds.isin(set(builds[table["family"] == "iCE40"]))]


# What each kind of run holds, and where to inject: (design, tool prefix, native name) per metric.
RUNS: dict[str, tuple[Callable[[pd.DataFrame], pd.DataFrame], dict[str, tuple[str, str, str]]]] = {
    "whole matrix": (lambda t: t, {"bram": ("follower_1cam", "nextpnr", "DP16KD"),
                                   "logic": ("follower_1cam", "nextpnr", "TRELLIS_COMB"),
                                   "fmax": ("follower_1cam", "nextpnr", "$glbnet$cam_pclk")}),
    "yosys only (leaf cores)": (_leaf, {"bram": ("camera_line", "yosys", "DP16KD"),
                                        "logic": ("camera_line", "yosys", "LUT4")}),
    "iCE40 only": (_ice40, {"bram": ("camera_line", "yosys", "SB_RAM40_4K"),
                                                         "logic": ("follower_1cam", "nextpnr", "ICESTORM_LC"),
                                                         "fmax": ("follower_1cam", "nextpnr", "cam_pclk")}),
    "vendor import only": (lambda t: t[t["toolchain"] == "diamond"],
                           {"bram": ("follower_1cam", "diamond", "Number of block RAMs"),
                            "logic": ("follower_1cam", "diamond", "Number of SLICEs"),
                            "fmax": ("follower_1cam", "diamond", 'FREQUENCY NET "clk"')}),
}
CHANGES = {"bram": ("used", lambda v: v + 1), "logic": ("used", lambda v: (v * 1.01).round()),
           "fmax": ("fmax_mhz", lambda v: v * 0.9)}
CASES = [(run, metric) for run, (_, where) in RUNS.items() for metric in where]


def row_of(table: pd.DataFrame, design: str, tool: str, native_name: str) -> pd.Index:
    hit = table.index[(table["design"] == design) & (table["native_name"].astype(str).str.startswith(native_name))
                      & table["tool"].astype(str).str.startswith(tool)]
    assert len(hit) >= 1, (design, tool, native_name)
    return hit[:1]


def injected(run: pd.DataFrame, where: tuple[str, str, str], metric: str) -> pd.DataFrame:
    column, change = CHANGES[metric]
    run = run.copy()
    rows = row_of(run, *where)
    run.loc[rows, column] = change(run.loc[rows, column].astype(float))
    return run


@pytest.fixture
def gate(tmp_path: Path) -> Callable[..., tuple[int, str]]:
    """Write a run's results.csv and a baseline (the committed one, plus the Diamond import), run the gate."""
    baseline = tmp_path / "baseline"
    baseline.mkdir()
    (baseline / "rules.toml").write_text((regress.DEFAULT_RULES).read_text())
    (baseline / "results.csv").write_text(to_csv(pd.concat([BASELINE, DIAMOND], ignore_index=True)))

    def run(results: pd.DataFrame, rules: str | None = None) -> tuple[int, str]:
        if rules is not None:
            (baseline / "rules.toml").write_text(rules)
        path = tmp_path / "results.csv"
        path.write_text(to_csv(results))
        summary = tmp_path / "summary.md"
        summary.unlink(missing_ok=True)
        status = main(["regress", "--results", str(path), "--baseline", str(baseline), "--summary", str(summary)])
        return status, summary.read_text()
    return run


def _run(kind: str) -> pd.DataFrame:
    select, _ = RUNS[kind]
    return select(pd.concat([BASELINE, DIAMOND], ignore_index=True)).reset_index(drop=True)


@pytest.mark.parametrize("kind", list(RUNS))
def test_an_unchanged_run_passes(kind: str, gate) -> None:
    status, report = gate(_run(kind))
    assert status == 0, report
    assert report.startswith("## Regression gate: PASS") and " same" in report


@pytest.mark.parametrize(("kind", "metric"), CASES, ids=[f"{k}: {m}" for k, m in CASES])
def test_injected_regressions_fail(kind: str, metric: str, gate) -> None:
    where = RUNS[kind][1][metric]
    status, report = gate(injected(_run(kind), where, metric))
    assert status == 1, report
    assert report.startswith("## Regression gate: FAIL") and "1 regression" in report
    assert f"| regression | {where[0]} |" in report


def test_a_clock_nextpnr_renamed_is_still_compared(gate) -> None:
    """The same clock (its source, the record's clock) under another nextpnr net name, 10 % slower: a regression,
    not a clock gone and a new one."""
    run = injected(_run("whole matrix"), ("follower_1cam", "nextpnr", "$glbnet$cam_pclk"), "fmax")
    run.loc[row_of(run, "follower_1cam", "nextpnr", "$glbnet$cam_pclk"), "native_name"] = "$glbnet$line.pclk"
    status, report = gate(run)
    assert status == 1 and "1 regression" in report and "| missing |" not in report and "| new |" not in report


def test_a_leaf_core_changed_by_hand_fails(gate) -> None:
    """The issue's reproduction: pwm's LUT4 (19 then, the baseline's count now) to 999 in a yosys-only table."""
    run = BASELINE[BASELINE["design"] == "pwm"].copy()
    lut4 = (run["native_name"] == "LUT4") & (run["target"] == "synth_ecp5")
    before = int(float(run.loc[lut4, "used"].iloc[0]))
    run.loc[lut4, "used"] = 999
    status, report = gate(run)
    assert status == 1 and f"| regression | pwm | synth_ecp5 | yosys | logic | LUT4 |  | {before} | 999 |" in report


def test_improvements_pass_and_times_are_reported_not_gated() -> None:
    """Fewer LUTs is an improvement; a stage three times slower and using twice the memory (this machine's spread)
    is listed as reported and does not fail."""
    run = injected(BASELINE, ("follower_1cam", "nextpnr", "TRELLIS_COMB"), "logic")
    run.loc[row_of(run, "follower_1cam", "nextpnr", "TRELLIS_COMB"), "used"] -= 30
    seconds = run.index[(run["design"] == "follower_1cam") & (run["resource"] == "seconds")][:1]
    memory = run.index[(run["design"] == "follower_1cam") & (run["resource"] == "peak_memory_mb")][:1]
    run.loc[seconds, "used"] = run.loc[seconds, "used"].astype(float) * 3 + 20
    run.loc[memory, "used"] = run.loc[memory, "used"].astype(float) * 2 + 100
    changes = regress.compare(run, BASELINE, RULES)
    assert not regress.failed(changes, RULES)
    counts = changes["status"].value_counts()
    assert counts.get("improved") == 1 and counts.get("reported") == 2
    report = regress.render(changes, RULES)
    target = run.loc[row_of(run, "follower_1cam", "nextpnr", "TRELLIS_COMB"), "target"].iloc[0]
    assert report.startswith("## Regression gate: PASS") and f"| improved | follower_1cam | {target} |" in report
    assert report.count("| reported | follower_1cam |") == 2


def test_any_fmax_change_counts() -> None:
    """Fmax is exact: 0.1 % slower fails, 0.1 % faster is an improvement."""
    rows = row_of(BASELINE, "follower_1cam", "nextpnr", "$glbnet$cam_pclk")
    for factor, status in ((0.999, "regression"), (1.001, "improved")):
        run = BASELINE.copy()
        run.loc[rows, "fmax_mhz"] = run.loc[rows, "fmax_mhz"].astype(float) * factor
        changes = regress.compare(run, BASELINE, RULES)
        assert changes["status"].value_counts().get(status) == 1 and regress.failed(changes, RULES) == (
            status == "regression")


def test_other_tool_versions_are_not_compared() -> None:
    run = injected(BASELINE, ("follower_1cam", "nextpnr", "DP16KD"), "bram")
    run.loc[run["tool"] == "nextpnr-ecp5", "tool_version"] = "0.12 (a newer nextpnr)"
    changes = regress.compare(run, BASELINE, RULES)
    assert not regress.failed(changes, RULES)
    assert (changes[changes["tool"] == "nextpnr-ecp5"]["status"] == "incomparable").all()
    assert "tools 0.11.1" in regress.render(changes, RULES)


def test_a_gate_that_compares_nothing_fails_unless_a_rule_allows_it(gate) -> None:
    run = BASELINE[BASELINE["design"] == "pwm"].copy()
    run["tool_version"] = "0.71"  # a newer yosys measured every metric, the stage timings too
    status, report = gate(run)
    assert status == 1, report
    others = len(regress.compare(BASELINE, BASELINE, RULES)) + len(DIAMOND) - len(run)  # every other build's
    assert f"**nothing compared: {len(run)} metrics incomparable because the tool versions differ (yosys  -> 0.71, " \
           f"yosys 0.70 -> 0.71); {others} metrics of builds this run did not run**" in report
    rules = (regress.DEFAULT_RULES).read_text() + "\n[gate]\nallow_nothing_compared = true\n"
    status, report = gate(run, rules)
    assert status == 0 and "(allowed by [gate] allow_nothing_compared)" in report


def test_only_the_runs_builds_are_compared(tmp_path: Path, gate) -> None:
    """A results table updated by a filtered run: the builds its build list names are compared, the rows it
    kept from earlier runs are not rebuilt, so a difference there is not this run's."""
    run = injected(BASELINE, ("follower_1cam", "nextpnr", "DP16KD"), "bram")
    (tmp_path / "builds.csv").write_text("design,target,toolchain,status\npwm,synth_ecp5,yosys+nextpnr,built\n")
    status, report = gate(run)
    assert status == 0, report
    assert f"{len(BASELINE[(BASELINE['design'] == 'pwm') & (BASELINE['target'] == 'synth_ecp5')])} same" in report
    assert "not rebuilt" in report and "| regression |" not in report


def test_a_lost_metric_fails() -> None:
    run = BASELINE.drop(row_of(BASELINE, "follower_1cam", "nextpnr", "DP16KD"))
    assert regress.compare(run, BASELINE, RULES)["status"].value_counts().get("missing") == 1


def test_update_baseline_after_a_filtered_run_keeps_every_other_row_once(tmp_path: Path) -> None:
    """A filtered run's results.csv holds every build's rows, its builds.csv only the builds it ran: only those
    are accepted, and every other metric stays in the baseline once."""
    baseline = tmp_path / "baseline"
    shutil.copytree(BASELINE_DIR, baseline)
    others = BASELINE[BASELINE["design"] != "camera_line"]
    ran = injected(BASELINE[BASELINE["design"] == "camera_line"], ("camera_line", "yosys", "DP16KD"), "bram")
    results = tmp_path / "results.csv"
    results.write_text(to_csv(pd.concat([others, ran], ignore_index=True)))
    builds = ran[["design", "target", "toolchain"]].drop_duplicates().assign(status="built")
    (tmp_path / "builds.csv").write_text(builds.to_csv(index=False))
    assert main(["regress", "--results", str(results), "--baseline", str(baseline), "--update-baseline"]) == 0
    accepted = read_table(baseline / "results.csv", RESULTS)
    assert len(accepted) == len(BASELINE)
    camera = accepted[(accepted["design"] == "camera_line") & (accepted["native_name"] == "DP16KD")
                      & (accepted["target"] == "synth_ecp5")]["used"].tolist()
    assert camera == [ran[(ran["native_name"] == "DP16KD") & (ran["target"] == "synth_ecp5")]["used"].iloc[0]]


def test_update_baseline_replaces_only_the_runs_builds(tmp_path: Path, capsys) -> None:
    baseline = tmp_path / "baseline"
    shutil.copytree(BASELINE_DIR, baseline)
    run = injected(BASELINE[BASELINE["design"] == "camera_line"], ("camera_line", "yosys", "DP16KD"), "bram")
    results = tmp_path / "results.csv"
    results.write_text(to_csv(run))
    assert main(["regress", "--results", str(results), "--baseline", str(baseline), "--update-baseline"]) == 0
    accepted = read_table(baseline / "results.csv", RESULTS)
    assert len(accepted) == len(BASELINE)
    def blocks(table: pd.DataFrame) -> list[float]:
        return table[(table["design"] == "camera_line") & (table["native_name"] == "DP16KD")
                     & (table["target"] == "synth_ecp5")]["used"].tolist()

    assert blocks(accepted) == [blocks(BASELINE)[0] + 1]  # the run's injected block, not the old baseline's
    assert main(["regress", "--results", str(results), "--baseline", str(baseline)]) == 0
    (baseline / "rules.toml").write_text("[[rules]]\nresource = 1\nkind = 'exact'\n")
    assert main(["regress", "--results", str(results), "--baseline", str(baseline)]) == 2
    assert "rules.toml" in capsys.readouterr().err
