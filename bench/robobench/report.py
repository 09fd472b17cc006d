"""One self-contained HTML report per run (reports/report.html): the regression gate, the quality goals, the
paper's Tables 1 to 4 and the plots inline as SVG, no file or network fetched when it is opened. A headless
Chromium, when installed, renders it to a PNG (`robobench report --screenshot`): the check that it displays."""

from __future__ import annotations

import html
import shutil
import subprocess
from pathlib import Path

import pandas as pd

from robobench import regress
from robobench.fileio import write_atomically
from robobench.goals import goal_table
from robobench.tables import PUBLISHED, TABLES, TEMPLATES, long_table, render

REPORT_NAME = "report.html"
CHROMIUM = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")
PLOT_TITLES = {"fig9_resources": "Resource use per app (Fig. 9 style)", "fmax": "Fmax per app and clock",
               "trends": "Trends over the recorded runs"}


def _gate_html(results: pd.DataFrame, baseline: Path) -> str:
    if not (baseline / "results.csv").is_file():
        return "<p>No baseline committed yet.</p>"
    changes = regress.compare(results, pd.read_csv(baseline / "results.csv"), regress.load_rules(baseline /
                                                                                                  "rules.toml"))
    verdict = "FAIL" if regress.failed(changes) else "PASS"
    counts = ", ".join(f"{n} {s}" for s, n in changes["status"].value_counts().items())
    shown = changes[changes["status"] != "same"][["status", "design", "target", "tool", "resource", "native_name",
                                                  "clock", "value_base", "value_new"]]
    table = shown.to_html(index=False, na_rep="", border=0) if len(shown) else "<p>Nothing changed.</p>"
    return f"<p><strong>{verdict}</strong>: {html.escape(counts)}</p>\n{table}"


def write_report(results: pd.DataFrame, plots: Path, baseline: Path, path: Path) -> Path:
    published = pd.read_csv(PUBLISHED)
    tables = [render(long_table(results, spec, published), spec, "html") for spec in TABLES]
    svgs = [(PLOT_TITLES.get(p.stem, p.stem), _inline_svg(p)) for p in sorted(plots.glob("*.svg"))]
    first = results.iloc[0] if len(results) else None
    provenance = "no results" if first is None else (
        f"Commit {first.get('git_commit')}{' (dirty)' if first.get('git_dirty') is True else ''}, "
        f"run {first.get('run_date')} on {first.get('host')}, yosys backend {first.get('yosys_backend')}.")
    goals = goal_table(results).to_html(index=False, na_rep="", border=0)
    page = TEMPLATES.get_template("report.html.j2").render(
        provenance=provenance, gate=_gate_html(results, baseline), goals=goals, tables=tables, plots=svgs)
    write_atomically(path, page)
    return path


def _inline_svg(path: Path) -> str:
    text = path.read_text()
    return text[text.index("<svg"):]  # drop the XML prolog and doctype: inline SVG in HTML needs neither


def screenshot(page: Path, png: Path) -> str:
    """Render the page in headless Chromium; 'skipped: chromium not found' when none is installed."""
    browser = next((shutil.which(name) for name in CHROMIUM if shutil.which(name)), None)
    if browser is None:
        return "skipped: chromium not found (apt-get install chromium)"
    png.parent.mkdir(parents=True, exist_ok=True)
    subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                    f"--screenshot={png}", "--window-size=1400,4000", page.resolve().as_uri()],
                   check=True, capture_output=True, timeout=120)
    return f"wrote {png}"
