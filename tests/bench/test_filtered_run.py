# SPDX-License-Identifier: MIT
"""A filtered run changes what it built and nothing else: run on a copy of the committed reports, `robobench run
--core pwm` (a leaf core) leaves every byte of every output as it was but pwm's own rows (results, build list,
their lines in results.md), the run's summary (results.md's first lines, the report page's provenance and gate)
and what it adds to the store."""

from __future__ import annotations

import shutil
from pathlib import Path

from repository import REPOSITORY
from robobench.cli import main

DESIGN = "pwm"
RUN_SUMMARY = ("The last run: ", "Tools: ", "Rows from ")  # results.md's lines about the run itself
LAST_RUN = "<h2>The last run</h2>"
# The report page but for its provenance, the gate and what changed, and the last run's summary: this run's own.
PAGE_DETAIL = (("<h2>Quality goals</h2>", "<h2>What changed</h2>"), ("<h2>Goals missed</h2>", None))


def without(lines: list[str], prefix: str) -> list[str]:
    return [line for line in lines if not line.startswith(prefix)]


def test_a_filtered_run_of_a_leaf_core_changes_only_its_own_rows(tmp_path: Path, capsys) -> None:
    reports = tmp_path / "reports"
    shutil.copytree(REPOSITORY / "reports", reports)
    before = {path.relative_to(reports).as_posix(): path.read_bytes() for path in reports.rglob("*") if path.is_file()}
    assert main(["run", "--core", DESIGN, "--reports", str(reports)]) == 0, capsys.readouterr().err
    after = {path.relative_to(reports).as_posix(): path.read_bytes() for path in reports.rglob("*") if path.is_file()}
    assert sorted(after) == sorted(before), "no file added or removed"
    checked = {"results.csv", "builds.csv", "results.md", "report.html", "store.csv", "store_reuses.csv"}
    for name in ("results.csv", "builds.csv"):
        old, new = before[name].decode().splitlines(), after[name].decode().splitlines()
        assert without(new, f"{DESIGN},") == without(old, f"{DESIGN},"), f"{name}: only {DESIGN}'s rows change"
        assert [n for n, line in enumerate(new) if line.startswith(f"{DESIGN},")] == \
               [n for n, line in enumerate(old) if line.startswith(f"{DESIGN},")], f"{name}: in their places"
    old, new = before["results.md"].decode().splitlines(), after["results.md"].decode().splitlines()
    def kept(lines: list[str]) -> list[str]:
        return [line for line in lines if not line.startswith((*RUN_SUMMARY, f"| {DESIGN} |"))]
    assert kept(new) == kept(old), "results.md: the run summary and pwm's rows alone change"
    old_page, new_page = before["report.html"].decode(), after["report.html"].decode()
    def detail(page: str) -> str:  # the goal counts, and from the goals missed to the last run's summary
        return "".join(page[page.index(start):page.index(end or LAST_RUN)] for start, end in PAGE_DETAIL)
    assert detail(new_page) == detail(old_page), "the page's goals, tables and plots are as they were"
    for name in ("store.csv", "store_reuses.csv"):
        assert after[name].startswith(before[name]), f"{name}: appended to, never rewritten"
    for name in sorted(set(before) - checked):
        assert after[name] == before[name], f"{name} changed"
