# SPDX-License-Identifier: MIT
"""Everything a results table is published as, written in one place for `run`, `merge` and `report`: the
results (CSV and Markdown, with the run's build list), the goals, the paper's tables, the plots and the HTML
report; and, when the reports go to the project's own reports/ directory, cores/README.md and the README's
goals table."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from robobench import cores_table
from robobench.cores import REPOSITORY, libraries_digest
from robobench.digest import unless_written
from robobench.family_table import write_family_table
from robobench.fileio import write_atomically
from robobench.goals import write_goals
from robobench.names import REPORT_NAME
from robobench.plots import DEFAULT_COMPARE, check_compare, write_plots
from robobench.report import write_report
from robobench.results import write_results
from robobench.schema import RUN, to_csv
from robobench.store import latest_runs
from robobench.tables import Mapping, write_tables

PROJECT_REPORTS = REPOSITORY / "reports"


def publish(results: pd.DataFrame, reports: Path, store: pd.DataFrame, builds: pd.DataFrame | None = None,
            compare: tuple[str, ...] = DEFAULT_COMPARE, columns: Mapping | None = None) -> list[Path]:
    """Write every output of ``results`` under ``reports``; the paper's tables and plots read the latest run or
    import of each build from ``store`` (so imported vendor reports appear), or ``results`` without a store."""
    check_compare(compare)  # before anything is written: a bad --compare leaves every output as it was
    written = list(write_results(results, reports, builds))
    goals_path, goals_text = write_goals(results, reports)
    written.append(goals_path)
    if reports.resolve() == PROJECT_REPORTS.resolve():  # the project's own documents follow its own reports
        write_atomically(REPOSITORY / "cores" / "README.md", cores_table.render(results))
        update_readme(REPOSITORY / "README.md", "goals", goals_text[goals_text.index("| design |"):])
        written += [REPOSITORY / "cores" / "README.md", REPOSITORY / "README.md"]
    latest = latest_runs(store) if not store.empty else results
    tables = write_every_table(latest, reports / "tables", builds, columns)
    written += tables
    if reports.resolve() == PROJECT_REPORTS.resolve():
        table1 = (reports / "tables" / "table1.md").read_text()
        update_readme(REPOSITORY / "README.md", "table1", table1[table1.index("| resource"):])
    written += write_plots(latest, store if not store.empty else results, reports / "plots", compare)
    html_tables = [path.read_text() for path in tables if path.suffix == ".html"]
    written.append(write_report(results, html_tables, reports / "plots", reports / "baseline",
                                reports / REPORT_NAME, builds, reports / "sim"))
    return written


def write_every_table(results: pd.DataFrame, directory: Path, builds: pd.DataFrame | None = None,
                      columns: Mapping | None = None) -> list[Path]:
    """The paper's Tables 1 to 4 and Table 5, each family's column of open builds; rendered again only when what
    they show changed (digest.unless_written). No table prints a run's date, commit or host, so a rerun that
    measured the same renders nothing."""
    shown = [to_csv(results.drop(columns=list(RUN), errors="ignore")),
             "" if builds is None else builds.drop(columns=["run_date", "git_commit"], errors="ignore").to_csv(),
             repr(columns), libraries_digest(), str(directory.resolve())]
    return unless_written(shown, lambda: [*write_tables(results, directory, builds, columns),
                                          *write_family_table(results, directory, builds)])


def update_readme(readme: Path, name: str, markdown: str) -> None:
    """Put ``markdown`` between the README's markers for ``name`` (``<!-- goals:begin ... -->`` and
    ``<!-- goals:end -->``); a README without them is left alone."""
    text = readme.read_text()
    begin, end = f"<!-- {name}:begin (robobench run writes this) -->", f"<!-- {name}:end -->"
    if begin not in text or end not in text:
        return
    head, rest = text.split(begin, 1)
    write_atomically(readme, f"{head}{begin}\n{markdown}{end}{rest.split(end, 1)[1]}")
