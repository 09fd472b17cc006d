# SPDX-License-Identifier: MIT
"""The project robobench acts on, found as fusesoc finds its configuration: the nearest ``fusesoc.conf`` upward
from the current directory, or the directory ``--project`` names. One object knows where a command reads and
writes (the project's build tree, its reports directory, the store, the baseline) and is handed to every command.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, replace
from pathlib import Path

from robobench.errors import RobobenchError
from robobench.names import PAPER_TABLES, RESULTS_NAME, STORE_NAME

CONF_NAME = "fusesoc.conf"
REPORTS_NAME, BUILD_NAME, BASELINE_NAME = "reports", "build", "baseline"


@dataclass(frozen=True)
class Project:
    """A FuseSoC project: ``root`` holds its fusesoc.conf (or, without one, is its own core library) and its
    build tree; ``reports`` is where its results, tables, plots, store and baseline are (``root``/reports unless
    a command is given ``--reports``)."""

    root: Path
    reports: Path = None  # type: ignore[assignment]  # None: root/reports
    own_library: bool = False  # no fusesoc.conf: the root is the one core library, as `fusesoc --cores-root .`

    def __post_init__(self) -> None:
        object.__setattr__(self, "root", self.root.resolve())
        object.__setattr__(self, "reports", (self.reports or self.root / REPORTS_NAME).resolve())

    @property
    def declares_paper(self) -> bool:
        """Whether the project holds the paper's published tables (its reports/paper/resource_tables.csv): then
        its outputs compare its apps with them (Tables 1 to 4, the goals, Fig. 9); any other FuseSoC project gets
        its own results, Table 5 of what it built, the plots and the page."""
        return (self.own_reports / PAPER_TABLES).is_file()

    @property
    def conf(self) -> Path | None:
        return None if self.own_library else self.root / CONF_NAME

    @property
    def build(self) -> Path:
        return self.root / BUILD_NAME

    @property
    def own_reports(self) -> Path:
        """The project's own reports directory, whatever ``--reports`` a command was given."""
        return self.root / REPORTS_NAME

    @property
    def separate(self) -> bool:
        """Whether the reports go elsewhere than the project's own reports/ (``--reports DIR``)."""
        return self.reports != self.own_reports

    @property
    def results(self) -> Path:
        return self.reports / RESULTS_NAME

    @property
    def store(self) -> Path:
        return self.reports / STORE_NAME

    @property
    def baseline(self) -> Path:
        """The baseline a gate compares with: the reports directory's own, or, in a separate reports directory
        that has none, the project's (read, never written: an accepted run goes to :attr:`accepted_baseline`)."""
        own = self.reports / BASELINE_NAME
        return own if own.is_dir() or not self.separate else self.own_reports / BASELINE_NAME

    @property
    def accepted_baseline(self) -> Path:
        """Where `regress --update-baseline` writes: always inside the reports directory."""
        return self.reports / BASELINE_NAME

    def with_reports(self, reports: Path | None) -> Project:
        return self if reports is None else replace(self, reports=reports)

    def relative(self, path: Path | str) -> str:
        """``path`` as a committed output names it: relative to the project's root when it is inside it, else as
        given (a file of another machine's that an import read keeps the name it was given)."""
        absolute = Path(os.path.abspath(path))
        return absolute.relative_to(self.root).as_posix() if absolute.is_relative_to(self.root) else str(path)


def find(start: Path | None = None, project: Path | None = None, reports: Path | None = None) -> Project:
    """The project of ``project`` (a directory: its fusesoc.conf, or itself as its one core library), else the
    nearest directory holding a fusesoc.conf from ``start`` (the current directory) upward."""
    if project is not None:
        if not project.is_dir():
            raise RobobenchError(f"--project {project}: no such directory")
        return Project(project, reports, own_library=not (project / CONF_NAME).is_file())
    here = (start or Path.cwd()).resolve()
    for directory in (here, *here.parents):
        if (directory / CONF_NAME).is_file():
            return Project(directory, reports)
    raise RobobenchError(f"no {CONF_NAME} in {here} or any directory above it: run robobench in a FuseSoC project "
                         f"(a directory whose {CONF_NAME} names its core libraries), or name one with --project DIR")


_current: Project | None = None


def current() -> Project:
    """The project this process acts on: the one the command line chose (:func:`use`), else the one found from
    the current directory."""
    global _current
    if _current is None:
        _current = find()
    return _current


def current_or_none() -> Project | None:
    """The project :func:`use` chose, if any (nothing is searched for)."""
    return _current


def use(project: Project | None) -> Project | None:
    """Make ``project`` the one this process acts on (None: the one found from the current directory, when next
    asked for); returns it."""
    global _current
    _current = project
    return project


def shown(path: Path) -> str:
    """``path`` as a message names it: relative to the current directory when it is under it."""
    absolute = Path(os.path.abspath(path))
    here = Path.cwd()
    return str(absolute.relative_to(here)) if absolute.is_relative_to(here) else str(absolute)
