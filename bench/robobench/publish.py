# SPDX-License-Identifier: MIT
"""Everything a results table is published as, written in one place for `run`, `merge` and `report`: the
results (CSV and Markdown, with the build list), the goals, the paper's tables, the plots and the HTML report in
the project's reports directory; and, when that is the project's own reports/, the cores' table
(cores/README.md)."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from robobench import cores_table, fileio
from robobench.cores import libraries_digest
from robobench.digest import unless_written
from robobench.family_table import derived, write_family_table
from robobench.fileio import write_atomically
from robobench.goals import write_goals
from robobench.names import REPORT_NAME
from robobench.plots import DEFAULT_COMPARE, check_compare, write_plots
from robobench.project import Project
from robobench.report import write_report
from robobench.results import write_results
from robobench.schema import RUN, to_csv
from robobench.store import latest_runs
from robobench.tables import Mapping, write_tables

CORES_TABLE = Path("cores") / "README.md"  # in the project, beside the cores it lists


def publish(results: pd.DataFrame, project: Project, store: pd.DataFrame, builds: pd.DataFrame | None = None,
            compare: tuple[str, ...] = DEFAULT_COMPARE, columns: Mapping | None = None) -> list[Path]:
    """Write every output of ``results`` under the project's reports directory; the paper's tables and plots read
    the latest run or import of each build from ``store`` (so imported vendor reports appear), or ``results``
    without a store."""
    check_compare(compare)  # before anything is written: a bad --compare leaves every output as it was
    reports, paper = project.reports, project.declares_paper
    written = list(write_results(results, reports, builds))
    if paper:  # the goals are the paper's designs'
        written.append(write_goals(results, reports)[0])
    if not project.separate and (project.root / CORES_TABLE).is_file():  # a project that keeps one
        write_atomically(project.root / CORES_TABLE, cores_table.render(results))
        written.append(project.root / CORES_TABLE)
    latest = latest_runs(store) if not store.empty else results
    tables = write_every_table(latest, reports / "tables", builds, columns, paper)
    written += tables
    plots = write_plots(latest, store if not store.empty else results, reports / "plots", compare, paper)
    written += plots
    html_tables = [fileio.read_text(path) for path in tables if path.suffix == ".html"]
    written.append(write_report(results, html_tables, [p for p in plots if p.suffix == ".svg"], project.baseline,
                                reports / REPORT_NAME, builds, reports / "sim", paper=paper))
    return written


def write_every_table(results: pd.DataFrame, directory: Path, builds: pd.DataFrame | None = None,
                      columns: Mapping | None = None, paper: bool = True) -> list[Path]:
    """The paper's Tables 1 to 4 (``paper``: in the project that declares the paper's designs) and Table 5, each
    family's column of open builds; rendered again only when what they show changed (digest.unless_written). No
    table prints a run's date, commit or host, so a rerun that measured the same renders nothing."""
    shown = [to_csv(results.drop(columns=list(RUN), errors="ignore")),
             "" if builds is None else builds.drop(columns=["run_date", "git_commit"], errors="ignore").to_csv(),
             repr(columns), libraries_digest(), str(directory.resolve())]
    if not paper:
        layout = derived(results, builds)
        return unless_written([*shown, "derived"], lambda: write_family_table(results, directory, builds, layout))
    return unless_written(shown, lambda: [*write_tables(results, directory, builds, columns),
                                          *write_family_table(results, directory, builds)])
