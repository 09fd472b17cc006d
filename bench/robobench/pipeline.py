# SPDX-License-Identifier: MIT
"""What `robobench run` and `robobench merge` do, behind the command line: build (or reuse) the selected matrix
entries, turn their reports into rows, update the results table, append the store, and publish everything."""

from __future__ import annotations

import math
import shutil
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from robobench.build import BuildOutcome, BuildSpec, load_spec
from robobench.cache import build_or_reuse, kept_toolchain_identity
from robobench.lock import holding_the_build_tree
from robobench.matrix import MatrixEntry
from robobench.names import RESULTS_NAME
from robobench.progress import reporter, skipped_line
from robobench.publish import publish
from robobench.results import (
    Skipped,
    build_list,
    merged_build_list,
    provenance,
    read_results,
    results_table,
    update,
    write_results,
)
from robobench.schema import RESULTS, empty, typed
from robobench.store import append
from robobench.store import check as check_store
from robobench.tables import Mapping
from robobench.toolchain import check_toolchain, tool_environment


@dataclass
class Run:
    """What a run did: its builds' outcomes, the rows they gave, the whole updated table, what it wrote and what
    it added to the store."""

    outcomes: list[BuildOutcome]
    rows: pd.DataFrame
    table: pd.DataFrame
    written: list[Path]
    stored: str

    @property
    def failed(self) -> bool:
        return any(outcome.status == "failed" for outcome in self.outcomes)  # "does not fit" is a result


def existing_results(reports: Path) -> pd.DataFrame:
    """The results table a run or merge updates, empty in a new reports directory."""
    path = reports / RESULTS_NAME
    return read_results(path) if path.exists() else empty(RESULTS)


def run(entries: list[MatrixEntry], reports: Path, store: Path, jobs: int, use_cache: bool = True,
        as_json: bool = False, columns: Mapping | None = None, results_only: bool = False) -> Run:
    """Build each entry (a vendor one only where its program is on PATH, else it is skipped and says why), in
    ``jobs`` threads; update ``reports``' results with the builds' rows, append them to ``store``, publish (with
    ``results_only``, the results and the build list alone: a CI matrix job's, which `merge` publishes). One
    run at a time in a checkout: a second waits for the build tree's lock (robobench.lock)."""
    check_toolchain()
    _check_tables(reports, store)
    with holding_the_build_tree():
        return _run(entries, reports, store, jobs, use_cache, as_json, columns, results_only)


def _check_tables(reports: Path, store: Path) -> None:
    """A broken results table or store stops a run or merge at once, before it waits for another run."""
    existing_results(reports)
    check_store(store)


def _run(entries: list[MatrixEntry], reports: Path, store: Path, jobs: int, use_cache: bool, as_json: bool,
         columns: Mapping | None, results_only: bool) -> Run:
    env = tool_environment()
    existing = existing_results(reports)  # read again under the lock: another run may have replaced it
    runnable = [e for e in entries if not e.program or shutil.which(e.program)]
    skipped = [Skipped(e.design, e.target, e.flow, f"{e.program} not on PATH (run on a licensed machine, or "
                                                     f"`robobench import` its reports)")
               for e in entries if e not in runnable]
    for entry in skipped:
        print(skipped_line(entry, as_json))
    specs = [load_spec(entry.vlnv, entry.target) for entry in runnable]
    with ThreadPoolExecutor(max_workers=jobs) as pool, reporter(len(specs), as_json=as_json) as report:
        futures = {i: pool.submit(build_or_reuse, specs[i], env, use_cache) for i in longest_first(specs, existing)}
        for future in as_completed(futures.values()):
            report(future.result())
    tools = kept_toolchain_identity(env["ROBOBENCH_YOSYS"])
    outcomes = [futures[i].result() for i in range(len(specs))]  # the matrix's order, whatever ran first
    shared = provenance(env["ROBOBENCH_YOSYS"])
    rows = results_table(outcomes, shared)
    builds = build_list(outcomes, skipped, shared, tools)
    table = update(existing, rows, builds[builds["status"] != "skipped"])
    appended = append(rows, store)  # no rows (every build skipped or failed): the store is read, not written
    written = list(write_results(table, reports, builds)) if results_only else \
        publish(table, reports, appended.measured, builds, columns=columns)
    return Run(outcomes, rows, table, written, appended.summary(store))


def longest_first(specs: list[BuildSpec], results: pd.DataFrame) -> list[int]:
    """The indices of ``specs``, the builds that took longest last time (their tools' ``seconds`` rows in
    ``results``) first, and before them those never timed: with several builds at once, a long build started
    last would keep one worker busy while the others wait at the end of the run."""
    timed = results[results["resource"] == "seconds"].groupby(["design", "target"])["used"].sum()
    expected = [float(timed.get((spec.design, spec.target), math.inf)) for spec in specs]
    return sorted(range(len(specs)), key=lambda i: -expected[i])


def merge(paths: list[Path], reports: Path, store: Path, columns: Mapping | None = None) -> Run:
    """Join the results tables of separate runs (CI matrix jobs) into ``reports``' table, as one run."""
    tables = [read_results(path) for path in paths]
    _check_tables(reports, store)
    with holding_the_build_tree():
        return _merge(paths, tables, reports, store, columns)


def _merge(paths: list[Path], tables: list[pd.DataFrame], reports: Path, store: Path,
           columns: Mapping | None) -> Run:
    merged = typed(pd.concat(tables, ignore_index=True), RESULTS)
    builds = merged_build_list(zip(paths, tables, strict=True))
    table = update(existing_results(reports), merged, builds)
    appended = append(merged, store)  # the merged runs are runs of the store like any other
    return Run([], merged, table, publish(table, reports, appended.measured, builds, columns=columns),
               appended.summary(store))
