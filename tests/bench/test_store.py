# SPDX-License-Identifier: MIT
"""The store grows with change, not with runs: a build measured again as the store last had it is one reuse line
naming the run it repeats, load() writes every run out as if its rows had been copied, and measured() (what the
tables and plots read) stays as it was."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from repository import REPOSITORY
from robobench.schema import RESULTS, REUSES, read_table
from robobench.store import append, load, measured, reuses_path

COMMITTED = read_table(REPOSITORY / "reports" / "results.csv", RESULTS)
BUILD = COMMITTED[(COMMITTED["design"] == "pwm") & (COMMITTED["target"] == "synth_ecp5")]


def run_of(rows: pd.DataFrame, date: str, commit: str) -> pd.DataFrame:
    return rows.assign(run_date=date, git_commit=commit, git_dirty=False, host="here")


def test_a_rerun_that_measures_the_same_is_one_line(tmp_path: Path) -> None:
    store = tmp_path / "store.csv"
    assert len(BUILD) > 3
    first = append(run_of(BUILD, "2026-01-01T00:00:00+00:00", "a" * 40), store)
    assert (first.added_rows, first.reused_builds) == (len(BUILD), 0)
    size = store.stat().st_size
    append(run_of(BUILD, "2026-01-02T00:00:00+00:00", "b" * 40), store)
    third_run = append(run_of(BUILD, "2026-01-03T00:00:00+00:00", "c" * 40), store)
    assert store.stat().st_size == size, "no row copied"
    assert (third_run.added_rows, third_run.reused_builds) == (0, 1)
    assert "added 0 rows" in third_run.summary(store) and "1 builds measured as before" in third_run.summary(store)
    assert third_run.measured.equals(first.measured) and third_run.measured.equals(measured(store)), \
        "what the tables read does not grow with the runs"
    whole = load(store)
    reuses = read_table(reuses_path(store), REUSES)
    assert reuses["same_as"].tolist() == ["2026-01-01T00:00:00+00:00"] * 2, "each names the run that measured it"
    assert reuses["git_commit"].tolist() == ["b" * 40, "c" * 40]
    assert whole.groupby("run_date").size().tolist() == [len(BUILD)] * 3, "every run written out"
    third = whole[whole["run_date"] == "2026-01-03T00:00:00+00:00"]
    assert set(third["git_commit"]) == {"c" * 40}
    assert third.drop(columns=["run_date", "git_commit"]).reset_index(drop=True).equals(
        whole[whole["run_date"] == "2026-01-01T00:00:00+00:00"].drop(columns=["run_date", "git_commit"])
        .reset_index(drop=True))


def test_a_changed_measurement_is_stored_whole(tmp_path: Path) -> None:
    store = tmp_path / "store.csv"
    append(run_of(BUILD, "2026-01-01T00:00:00+00:00", "a" * 40), store)
    changed = BUILD.copy()
    changed.loc[changed.index[0], "used"] += 1
    append(run_of(changed, "2026-01-02T00:00:00+00:00", "b" * 40), store)
    back = append(run_of(BUILD, "2026-01-03T00:00:00+00:00", "c" * 40), store)  # differs from the latest again
    assert len(read_table(store, RESULTS)) == 3 * len(BUILD) and not reuses_path(store).exists()
    assert (len(back.measured), back.added_rows, back.reused_builds) == (3 * len(BUILD), len(BUILD), 0)


def test_only_the_builds_that_repeat_are_reuses(tmp_path: Path) -> None:
    store = tmp_path / "store.csv"
    other = COMMITTED[(COMMITTED["design"] == "uart_rx") & (COMMITTED["target"] == "synth_ecp5")]
    append(run_of(pd.concat([BUILD, other]), "2026-01-01T00:00:00+00:00", "a" * 40), store)
    changed = other.copy()
    changed.loc[changed.index[0], "used"] += 1
    append(run_of(pd.concat([BUILD, changed]), "2026-01-02T00:00:00+00:00", "b" * 40), store)
    reuses = read_table(reuses_path(store), REUSES)
    assert reuses[["design", "target"]].values.tolist() == [["pwm", "synth_ecp5"]]
    assert len(read_table(store, RESULTS)) == len(BUILD) + 2 * len(other)
