# SPDX-License-Identifier: MIT
"""What `robobench run` and `robobench merge` do, behind the command line: build (or reuse) the selected matrix
entries, turn their reports into rows, update the results table, append the store, and publish everything."""

from __future__ import annotations

import math
import shutil
from collections.abc import Mapping as Environment
from concurrent.futures import Future, ThreadPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from robobench import fileio, interrupt
from robobench.build import BuildOutcome, BuildSpec, load_spec
from robobench.cache import build_or_reuse, kept_toolchain_identity
from robobench.fileio import remove_leftovers
from robobench.interrupt import Interrupted
from robobench.lock import holding_the_build_tree
from robobench.matrix import MatrixEntry
from robobench.names import RESULTS_NAME
from robobench.progress import reporter, skipped_line
from robobench.project import Project
from robobench.publish import publish
from robobench.results import (
    Skipped,
    build_list,
    merged_build_list,
    provenance,
    read_builds,
    read_results,
    results_table,
    update,
    write_results,
)
from robobench.schema import BUILDS, RESULTS, empty, typed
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


def existing_builds(reports: Path) -> pd.DataFrame:
    """The build list a run or merge updates (every build's last status), empty in a new reports directory."""
    builds = read_builds(reports / RESULTS_NAME)
    return builds if builds is not None else empty(BUILDS)


def run(entries: list[MatrixEntry], project: Project, store: Path, jobs: int, use_cache: bool = True,
        as_json: bool = False, columns: Mapping | None = None, results_only: bool = False) -> Run:
    """Build each entry (a vendor one only where its program is on PATH, else it is skipped and says why), in
    ``jobs`` threads; update the project's reports directory (results and build list: the rows of the builds of
    this run replace theirs) and append the builds' rows to ``store``, then publish (with ``results_only``, the
    results and the build list alone: a CI matrix job's, which `merge` publishes). What is written lands together
    or not at all (fileio.all_or_nothing): a run stopped at any point leaves every file as it was. One run at a
    time in a project: a second waits for the build tree's lock (robobench.lock)."""
    check_toolchain()
    _check_tables(project.reports, store)
    with holding_the_build_tree(project.build):
        remove_leftovers(project.reports)
        return _run(entries, project, store, jobs, use_cache, as_json, columns, results_only)


def _check_tables(reports: Path, store: Path) -> None:
    """A broken results table, build list or store stops a run or merge at once, before it waits for another."""
    existing_results(reports)
    existing_builds(reports)
    check_store(store)


def _run(entries: list[MatrixEntry], project: Project, store: Path, jobs: int, use_cache: bool, as_json: bool,
         columns: Mapping | None, results_only: bool) -> Run:
    env = tool_environment()
    existing = existing_results(project.reports)  # read again under the lock: another run may have replaced it
    runnable = [e for e in entries if not e.problem and (not e.program or shutil.which(e.program))]
    skipped = [Skipped(e.design, e.target, e.flow, e.problem or f"{e.program} not on PATH (run on a licensed "
                                                                f"machine, or `robobench import` its reports)")
               for e in entries if e not in runnable]
    for entry in skipped:
        print(skipped_line(entry, as_json))
    specs = [load_spec(entry.vlnv, entry.target) for entry in runnable]
    outcomes = build_all(specs, env, jobs, use_cache, as_json, longest_first(specs, existing))
    try:
        tools = kept_toolchain_identity(env["ROBOBENCH_YOSYS"])
        shared = provenance(env["ROBOBENCH_YOSYS"])
        rows = results_table(outcomes, shared)
        builds = build_list(outcomes, skipped, shared, tools)
        table = update(existing, rows, builds[builds["status"] != "skipped"])
        every_build = update(existing_builds(project.reports), builds, builds, BUILDS)
        with fileio.all_or_nothing():
            appended = append(rows, store)  # no rows (every build skipped or failed): the store is read, not written
            written = list(write_results(table, project.reports, every_build)) if results_only else \
                publish(table, project, appended.measured, every_build, columns=columns)
    except KeyboardInterrupt:
        raise Interrupted(f"{_builds(len(outcomes))} finished and kept, 0 discarded; nothing written") from None
    return Run(outcomes, rows, table, written, appended.summary(store))


def build_all(specs: list[BuildSpec], env: Environment[str, str], jobs: int, use_cache: bool, as_json: bool,
              order: list[int]) -> list[BuildOutcome]:
    """Build or reuse every spec, ``jobs`` at once, starting them in ``order``, reporting each as it finishes;
    the outcomes in the specs' order. On Ctrl-C or SIGTERM the builds under way are stopped (interrupt) and
    discarded, those not started are not, and Interrupted says how many finished."""
    pool = ThreadPoolExecutor(max_workers=jobs)
    futures: dict[int, Future[BuildOutcome]] = {}
    try:
        with reporter(len(specs), as_json=as_json) as report:
            futures = {i: pool.submit(_build_or_reuse, specs[i], env, use_cache) for i in order}
            for future in as_completed(futures.values()):
                report(future.result())
    except KeyboardInterrupt:
        interrupt.stop()  # the signal handler did already, unless the interrupt came another way
        pool.shutdown(wait=True, cancel_futures=True)
        done = [f for f in futures.values() if f.done() and not f.cancelled()]
        kept = sum(1 for f in done if f.exception() is None)
        stopped = [f.exception() for f in done if isinstance(f.exception(), interrupt.Stopped)]
        discarded = sum(1 for error in stopped if not isinstance(error, interrupt.NotStarted))
        waiting = len(specs) - kept - discarded
        raise Interrupted(f"{_builds(kept)} finished and kept, {discarded} discarded"
                          + (f", {waiting} not started" if waiting else "")) from None
    finally:
        pool.shutdown(wait=True, cancel_futures=True)
    return [futures[i].result() for i in range(len(specs))]  # the matrix's order, whatever ran first


def _builds(count: int) -> str:
    return f"{count} build{'' if count == 1 else 's'}"


def _build_or_reuse(spec: BuildSpec, env: Environment[str, str], use_cache: bool) -> BuildOutcome:
    interrupt.check(begun=False)  # a worker freed by a stopped build takes no other
    return build_or_reuse(spec, env, use_cache)


def longest_first(specs: list[BuildSpec], results: pd.DataFrame) -> list[int]:
    """The indices of ``specs``, the builds that took longest last time (their tools' ``seconds`` rows in
    ``results``) first, and before them those never timed: with several builds at once, a long build started
    last would keep one worker busy while the others wait at the end of the run."""
    timed = results[results["resource"] == "seconds"].groupby(["design", "target"])["used"].sum()
    expected = [float(timed.get((spec.design, spec.target), math.inf)) for spec in specs]
    return sorted(range(len(specs)), key=lambda i: -expected[i])


def merge(paths: list[Path], project: Project, store: Path, columns: Mapping | None = None) -> Run:
    """Join the results tables of separate runs (CI matrix jobs) into the project's reports, as one run."""
    tables = [read_results(path) for path in paths]
    _check_tables(project.reports, store)
    with holding_the_build_tree(project.build):
        return _merge(paths, tables, project, store, columns)


def _merge(paths: list[Path], tables: list[pd.DataFrame], project: Project, store: Path,
           columns: Mapping | None) -> Run:
    merged = typed(pd.concat(tables, ignore_index=True), RESULTS)
    builds = merged_build_list(zip(paths, tables, strict=True), provenance())
    table = update(existing_results(project.reports), merged, builds)
    every_build = update(existing_builds(project.reports), builds, builds, BUILDS)
    try:
        with fileio.all_or_nothing():
            appended = append(merged, store)  # the merged runs are runs of the store like any other
            written = publish(table, project, appended.measured, every_build, columns=columns)
    except KeyboardInterrupt:
        raise Interrupted("nothing written") from None
    return Run([], merged, table, written, appended.summary(store))
