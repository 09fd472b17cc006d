# SPDX-License-Identifier: MIT
"""One self-contained HTML report per run (reports/report.html): the regression gate, the quality goals, the
paper's Tables 1 to 4 and the plots inline as SVG, no file or network fetched when it is opened. A headless
Chromium, when installed, renders it to a PNG (`robobench report --screenshot`): the check that it displays."""

from __future__ import annotations

import base64
import html
import shutil
import subprocess
from pathlib import Path

import pandas as pd

from robobench import fileio, regress
from robobench.fileio import write_atomically
from robobench.goals import goal_table
from robobench.project import current
from robobench.results import build_summary, provenance_line, this_run
from robobench.schema import cell_text
from robobench.tables import TEMPLATES

CHROMIUM = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")
PLOT_TITLES = {"fig9_resources": "Resource use per app (Fig. 9 style)", "fmax": "Fmax per app and clock",
               "families": "Each app on each device family (Table 5)",
               "trends": "Trends over the recorded runs"}


def _gate_html(results: pd.DataFrame, baseline: Path, builds: pd.DataFrame | None) -> tuple[str, str]:
    """The gate's verdict (a line, and why it compared nothing where it did not), and the table of what changed."""
    if not (baseline / regress.BASELINE_NAME).is_file():
        return "<p>No baseline committed yet.</p>", ""
    name = current().relative(baseline / regress.BASELINE_NAME)
    verdict = regress.evaluate(results, baseline, this_run(builds), name)
    counts = ", ".join(f"{n} {s}" for s, n in verdict.changes["status"].value_counts().items())
    shown = verdict.changes[verdict.changes["status"].isin(regress.SHOWN)][
        ["status", "design", "target", "tool", "resource", "native_name", "clock", "value_base", "value_new"]]
    table = _html_table(shown) if len(shown) else "<p>Nothing changed.</p>"
    reason = regress.nothing_compared(verdict.changes)
    note = f"<p>{html.escape(reason)}</p>\n" if reason else ""
    return (f"<p><strong>{'FAIL' if verdict.failed else 'PASS'}</strong> against "
            f"{html.escape(verdict.name)}: {html.escape(counts)}</p>\n{note}", table)


def write_report(results: pd.DataFrame, tables: list[str], plots: list[Path], baseline: Path, path: Path,
                 builds: pd.DataFrame | None = None, closed_loop: Path | None = None, paper: bool = True) -> Path:
    """The page, in the order a reader asks: the gate's verdict and what changed, the goals as counts with the
    misses listed, the paper's tables (as rendered to HTML), the plots (SVG files), what ``closed_loop`` holds of
    `robobench sim` (its plots inline, its animations as data URIs); then the detail: every goal, the last run.
    ``paper``: the project declares the paper's designs (this library); another project's page has its own name,
    its tables and plots, no paper and no goals."""
    svgs = [(PLOT_TITLES.get(p.stem, p.stem), _inline_svg(p)) for p in sorted(plots)]
    loop_svgs, loop_gifs = [], []
    if closed_loop is not None and closed_loop.is_dir():
        loop_svgs = [(p.stem.replace("_", " "), _inline_svg(p)) for p in sorted(closed_loop.glob("*.svg"))]
        loop_gifs = [(p.stem.replace("_", " "), base64.b64encode(p.read_bytes()).decode("ascii"))
                     for p in sorted(closed_loop.glob("*.gif"))]
    every_goal = goal_table(results) if paper else pd.DataFrame(columns=["verdict"])
    missed = every_goal[every_goal["verdict"].astype(str) != "met"]
    counts = f"{len(every_goal) - len(missed)} of {len(every_goal)} goals met, {len(missed)} missed" + \
        (" (listed below; every goal is at the end of the page)" if len(missed) else "")
    gate, changes = _gate_html(results, baseline, builds)
    page = TEMPLATES.get_template("report.html.j2").render(
        name="fpga-robotics" if paper else current().root.name, paper=paper,
        provenance=provenance_line(results), summary=build_summary(builds), gate=gate, changes=changes,
        goal_counts=counts, missed_goals=_html_table(missed, marked="verdict") if len(missed) else "",
        goals=_html_table(every_goal, marked="verdict"), tables=tables, plots=svgs, loop_plots=loop_svgs,
        loop_animations=loop_gifs)
    write_atomically(path, page)
    return path


def _html_table(table: pd.DataFrame, marked: str | None = None) -> str:
    """A plain HTML table: whole numbers without '.0', blanks empty; in the ``marked`` column, a cell that is not
    "met" gets class="missed" (shown red)."""
    head = "".join(f"<th>{html.escape(str(c))}</th>" for c in table.columns)
    rows = []
    for row in table.itertuples(index=False):
        cells = []
        for column, value in zip(table.columns, row, strict=True):
            text = html.escape(cell_text(value))
            missed = column == marked and text and text != "met"
            cells.append(f'<td class="missed">{text}</td>' if missed else f"<td>{text}</td>")
        rows.append("<tr>" + "".join(cells) + "</tr>")
    return f"<table>\n<thead><tr>{head}</tr></thead>\n<tbody>\n" + "\n".join(rows) + "\n</tbody>\n</table>"


def _inline_svg(path: Path) -> str:
    text = fileio.read_text(path)
    return text[text.index("<svg"):]  # drop the XML prolog and doctype: inline SVG in HTML needs neither


def browser() -> str | None:
    """The headless Chromium on PATH, under any of its names, or None."""
    return next(filter(None, map(shutil.which, CHROMIUM)), None)


def screenshot(page: Path, png: Path) -> str:
    """Render the page in headless Chromium; 'skipped: chromium not found' when none is installed."""
    chromium = browser()
    if chromium is None:
        return "skipped: chromium not found (apt-get install chromium)"
    png.parent.mkdir(parents=True, exist_ok=True)
    subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                    f"--screenshot={png}", "--window-size=1400,4000", page.resolve().as_uri()],
                   check=True, capture_output=True, timeout=120)
    return f"wrote {png}"
