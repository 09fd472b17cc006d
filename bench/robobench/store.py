# SPDX-License-Identifier: MIT
"""The results store: one tidy CSV table (``reports/store.csv``) of every run and import, and beside it
(``store_reuses.csv``) the runs that measured again what the store already holds.

The store grows with change, not with runs: a build whose rows are what the store's latest rows of that build
already say (a reused build, an import read again) is recorded as one line naming the run whose rows it repeats
(``same_as``) with its own commit, date and host, not as a copy of those rows. :func:`load` gives the whole store
with every such run written out, so a reader sees one row per run and resource as ever; :func:`measured` gives
the measured rows alone, all the project's tables and plots need (a rerun repeats a measurement's numbers), and
does not grow with the runs.

CSV, because the store is committed with the project: a run's change reads as a diff, and pandas,
spreadsheets and shell tools read it without a driver. Each append rewrites its file through a temporary
file and a rename, so a run killed at any point leaves the previous, complete store.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from robobench.fileio import write_atomically
from robobench.project import shown
from robobench.results import BUILD_KEY, key_strings
from robobench.schema import RESULTS, REUSES, RUN, cell_text, empty, read_table, to_csv, typed

MEASURED = [name for name in RESULTS.names if name not in RUN]  # what two runs of one measurement share


def reuses_path(store: Path) -> Path:
    return store.with_name(f"{store.stem}_reuses.csv")


def _stored(store: Path) -> tuple[pd.DataFrame, pd.DataFrame]:
    rows = read_table(store, RESULTS) if store.is_file() else empty(RESULTS)
    reuses = read_table(reuses_path(store), REUSES) if reuses_path(store).is_file() else empty(REUSES)
    return rows, reuses


def _written_out(rows: pd.DataFrame, reuses: pd.DataFrame) -> pd.DataFrame:
    """``rows`` and, for every reuse in order, the rows it repeats with the reuse's own run columns."""
    if reuses.empty:
        return rows
    repeats = reuses.assign(key=key_strings(reuses, [*BUILD_KEY, "same_as"]))[["key", *RUN]]
    repeated = rows.drop(columns=list(RUN)).assign(key=key_strings(rows, [*BUILD_KEY, "run_date"]))
    copies = repeats.merge(repeated, on="key", how="inner")[rows.columns]
    return pd.concat([rows, copies], ignore_index=True, sort=False)


def measured(store: Path) -> pd.DataFrame:
    """The store's rows as measured, each once, without the runs that repeated them."""
    return _stored(store)[0]


def load(store: Path) -> pd.DataFrame:
    """The store's rows, every rerun written out, typed as results (an absent store is empty; one that is not a
    store is an error)."""
    return _written_out(*_stored(store))


def _measurements(rows: pd.DataFrame, keys: pd.Series) -> dict[str, list[tuple[str, ...]]]:
    """Per key (one per row of ``rows``): its rows as what they measured, in a fixed order, whatever run they came
    from. The cells are written as text once for the whole table, not once a build."""
    cells = rows.reindex(columns=MEASURED).map(cell_text).to_numpy().tolist()
    measured: dict[str, list[tuple[str, ...]]] = {}
    for key, row in zip(keys, cells, strict=True):
        measured.setdefault(key, []).append(tuple(row))
    return {key: sorted(group) for key, group in measured.items()}


def _latest_measured(rows: pd.DataFrame, reuses: pd.DataFrame) -> dict[str, tuple[str, list[tuple[str, ...]]]]:
    """Per build: the run that measured its latest rows (by run_date, a rerun's being its ``same_as``) and what
    those rows measured; found without writing the reruns out, which grow with every run."""
    newest: dict[str, tuple[str, str]] = {}  # build -> (its latest run's date, the run that measured it)
    dates = rows["run_date"].fillna("")
    measured = zip(key_strings(rows), dates, dates, strict=True)
    rerun = zip(key_strings(reuses), reuses["run_date"].fillna(""), reuses["same_as"].fillna(""), strict=True)
    for build, date, origin in [*measured, *rerun]:
        if build not in newest or str(date) >= newest[build][0]:
            newest[build] = (str(date), str(origin))
    wanted = {f"{build}|{origin}": build for build, (_, origin) in newest.items()}
    runs = key_strings(rows, [*BUILD_KEY, "run_date"])
    chosen = runs.isin(set(wanted))
    latest = _measurements(rows[chosen], runs[chosen].map(wanted))
    return {build: (origin, latest[build]) for build, (_, origin) in newest.items() if build in latest}


def check(store: Path) -> None:
    """Read the store and its reuse list, raising what :func:`load` would for a file that is not one."""
    _stored(store)


@dataclass(frozen=True)
class Appended:
    """What :func:`append` did: the store's measured rows after it (as :func:`measured` gives them), how many
    rows it added, and how many builds it recorded as reruns of an earlier run instead."""

    measured: pd.DataFrame
    added_rows: int
    reused_builds: int

    def summary(self, store: Path) -> str:
        return (f"added {self.added_rows} rows to {shown(store)}"
                + (f" ({self.reused_builds} builds measured as before: one line each in {reuses_path(store).name})"
                   if self.reused_builds else ""))


def append(rows: pd.DataFrame, store: Path) -> Appended:
    """Add ``rows`` to the store. Each build of ``rows`` whose measurement equals the store's latest of that
    build is recorded as a reuse of it."""
    stored, reuses = _stored(store)
    latest = _latest_measured(stored, reuses)
    fresh, repeated = [], []
    runs = key_strings(rows, [*BUILD_KEY, "run_date"])
    measured = _measurements(rows, runs)
    for key, group in rows.groupby(runs, sort=False):
        origin, previous = latest.get(key.rsplit("|", 1)[0], (None, None))
        if previous is not None and previous == measured[key]:
            first = group.iloc[0]
            repeated.append({**{name: first[name] for name in (*BUILD_KEY, *RUN)}, "same_as": origin})
        else:
            fresh.append(group)
    if fresh:
        stored = typed(pd.concat([stored, *fresh], ignore_index=True, sort=False), RESULTS)
        write_atomically(store, to_csv(stored))
    if repeated:
        reuses = typed(pd.concat([reuses, pd.DataFrame(repeated, columns=REUSES.names)], ignore_index=True),
                       REUSES)
        write_atomically(reuses_path(store), to_csv(reuses.reindex(columns=REUSES.names)))
    return Appended(stored, sum(len(group) for group in fresh), len(repeated))


def latest_runs(table: pd.DataFrame) -> pd.DataFrame:
    """Of every design x target x toolchain, the rows of its most recent run or import (by run_date); rows that
    lack a key or a date (an older store's) count as one group, dated earliest."""
    if table.empty:
        return table
    dates = table.reindex(columns=["run_date"])["run_date"].fillna("").astype(str)
    newest = dates.groupby(key_strings(table)).transform("max")
    return table[dates == newest]
