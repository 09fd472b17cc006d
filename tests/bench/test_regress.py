"""The regression gate by injection into the committed baseline (reports/baseline/results.csv, a real run):
+1 DP16KD, +1 % LUTs and -10 % Fmax each fail; an improvement and a change inside the Fmax band pass, and the
improvement is reported; a metric from other tool versions is reported as incomparable, not compared."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from robobench import regress
from robobench.cli import main
from robobench.cores import REPOSITORY

BASELINE_DIR = REPOSITORY / "reports" / "baseline"
BASELINE = pd.read_csv(BASELINE_DIR / "results.csv")
RULES = regress.load_rules(BASELINE_DIR / "rules.toml")


def row_of(table: pd.DataFrame, design: str, native_name: str) -> pd.Index:
    hit = table.index[(table["design"] == design) & (table["native_name"].astype(str).str.startswith(native_name))
                      & table["tool"].astype(str).str.startswith("nextpnr")]
    assert len(hit) >= 1, (design, native_name)
    return hit[:1]


def injected(column: str, native_name: str, change) -> pd.DataFrame:
    run = BASELINE.copy()
    rows = row_of(run, "follower_1cam", native_name)
    run.loc[rows, column] = change(run.loc[rows, column].astype(float))
    return run


def statuses(run: pd.DataFrame) -> pd.Series:
    return regress.compare(run, BASELINE, RULES)["status"].value_counts()


def test_the_baseline_passes_against_itself() -> None:
    changes = regress.compare(BASELINE, BASELINE, RULES)
    assert not regress.failed(changes) and set(changes["status"]) == {"same"}


@pytest.mark.parametrize(("column", "native", "change"), [
    ("used", "DP16KD", lambda v: v + 1),
    ("used", "TRELLIS_COMB", lambda v: (v * 1.01).round()),
    ("fmax_mhz", "$glbnet$cam_pclk", lambda v: v * 0.9),
], ids=["+1 DP16KD", "+1% LUT", "-10% Fmax"])
def test_injected_regressions_fail(column: str, native: str, change) -> None:
    changes = regress.compare(injected(column, native, change), BASELINE, RULES)
    assert regress.failed(changes)
    assert (changes["status"] == "regression").sum() == 1
    assert "| regression | follower_1cam | ulx3s |" in regress.render(changes)


def test_improvements_and_noise_pass() -> None:
    run = injected("used", "TRELLIS_COMB", lambda v: v - 5)
    rows = row_of(run, "follower_1cam", "$glbnet$cam_pclk")
    run.loc[rows, "fmax_mhz"] = run.loc[rows, "fmax_mhz"].astype(float) * 0.97  # inside the 5 % band
    changes = regress.compare(run, BASELINE, RULES)
    assert not regress.failed(changes)
    assert statuses(run).get("improved") == 1
    report = regress.render(changes)
    assert report.startswith("## Regression gate: PASS") and "| improved | follower_1cam | ulx3s |" in report


def test_other_tool_versions_are_not_compared() -> None:
    run = injected("used", "DP16KD", lambda v: v + 1)
    run.loc[run["tool"] == "nextpnr-ecp5", "tool_version"] = "0.12 (a newer nextpnr)"
    changes = regress.compare(run, BASELINE, RULES)
    assert not regress.failed(changes)
    assert (changes[changes["tool"] == "nextpnr-ecp5"]["status"] == "incomparable").all()
    assert "tools " in regress.render(changes)


def test_a_lost_metric_fails() -> None:
    run = BASELINE.drop(row_of(BASELINE, "follower_1cam", "DP16KD"))
    assert statuses(run).get("missing") == 1


def test_cli_exit_status_summary_and_update(tmp_path: Path, capsys) -> None:
    baseline = tmp_path / "baseline"
    baseline.mkdir()
    (baseline / "rules.toml").write_text((BASELINE_DIR / "rules.toml").read_text())
    run = tmp_path / "results.csv"
    BASELINE.to_csv(run, index=False)
    assert main(["regress", "--results", str(run), "--baseline", str(baseline), "--update-baseline"]) == 0
    injected("used", "DP16KD", lambda v: v + 1).to_csv(run, index=False)
    summary = tmp_path / "summary.md"
    assert main(["regress", "--results", str(run), "--baseline", str(baseline), "--summary", str(summary)]) == 1
    assert "FAIL" in capsys.readouterr().out and "| regression |" in summary.read_text()
    (baseline / "rules.toml").write_text("[[rules]]\nresource = 1\nkind = 'exact'\n")
    assert main(["regress", "--results", str(run), "--baseline", str(baseline)]) == 2
    assert "rules.toml" in capsys.readouterr().err
